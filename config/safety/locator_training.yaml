# How the committed column model (src/ekf_dqn_safety/models/person_columns.*) is made:
#   src/ekf_dqn_safety/scripts/train_locator.py            (this file is its default)
# The person_near pipeline with a per-column-bin head. Fewer training frames and epochs
# than person_near so that it trains in about half an hour on two shared cores; the
# held-out sets are person_near's (same seeds and worlds). The committed model was planned
# for 3 epochs and stopped after 2 for time (an epoch took 11-19 min on the busy machine):
# epochs 2 on a 3-epoch cosine schedule reproduces it.
arch: mobilenet_v2
pretrained: true
seed: 0
epochs: 2
schedule_epochs: 3        # cosine learning-rate schedule length (>= epochs)
batch: 64
lr: 0.0005
bins: 20                  # column bins across the image (80 px -> 4 columns each)
column_min_pixels: 2      # person pixels in range that make a bin positive
thresholds: [0.3, 0.4, 0.5, 0.6]  # the one with the best val bin F1 is written
near_distance: 1.2        # the generator's scene mix, as for person_near
min_visible_fraction: 0.03
sensors: config/sensors.yaml
datasets:
  train: {frames: 8000, seed: 1}
  val: {frames: 1000, seed: 2}
  test_rooms: {frames: 3000, seed: 3}
  test_track: {frames: 1000, seed: 4, file_world_share: 1.0,
               worlds: [config/worlds/track.yaml, config/worlds/track_people.yaml]}
