# One change from turn_away.yaml (read baseline.yaml and turn_away.yaml first): the near
# locator with the small classifier (src/ekf_dqn_safety/models/person_near_small/, MobileNetV2's
# first 11 feature blocks: 2.1 against 4.3 ms a frame, held-out accuracy 98.75 against
# 98.65 % on test_rooms). Question: does the faster classifier, which lets the training stack
# with the node keep up (issue 17 and 20's >= 250 steps/s), change what the node does on the
# scenarios? It becomes the default only if no goal is lost here against turn_away.
description: turn_away, then the small classifier (locator near_small)
runs_root: runs/safety_study_default/turn_away_near_small
shared_root: runs/safety_study_default
results: docs/results/safety_study_default/turn_away_near_small
safety_params: {ssm: {turn_away_speed: 0.5}}
locator: near_small
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [100, 101, 102, 103, 104]}
