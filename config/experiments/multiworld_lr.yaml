# Does a lower learning rate make the multi-world policy reach 80 % on the held-out rooms seed
# by seed? One change (dqn.learning_rate: 0.0005 instead of 0.001) on the recipe's group
# (epsilon x0.99, validated on ten rooms, 20 episodes), the same six study seeds, paired by
# seed; that group's runs are shared (same runs_root, OPENBLAS_NUM_THREADS=2 as they were):
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_lr.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_lr.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10 \
#     --compare 'multi_450_egocentric_60_validated_eps099,multi_450_egocentric_60_validated_eps099_lr5e-4'
# Why: a better-measured pick (multiworld_validation40.yaml, multiworld_validation_rooms20.yaml)
# and a larger replay (multiworld_replay.yaml) left the spread between seeds where it was, so
# the networks themselves may be what moves; the recipe already has a target network, Double
# DQN and a Huber loss.
# Rule, fixed before the runs: as multiworld_n_step.yaml's, the goal counts as met by a group
# if its mean over the six seeds is >= 80 % and at least five of the six reach 80 %; the lower
# rate joins the multi-world recipe if its mean is higher than the recipe's (86.0 %) and its
# count of seeds at >= 80 % no lower (five). Only then does it go to the report seeds 0-4
# (multiworld_report.yaml's rule: mean >= 80 % and four of five >= 80 %).
# Outcome (docs/results/multiworld_lr/cross_world.md): 81.2 +- 13.4 % on the held-out rooms
# (97, 89, 81.5, 66, 66, 88 %), four of six seeds >= 80 %, -4.8 points (paired p = 0.53):
# not taken, not run on the report seeds.
description: the multi-world recipe (epsilon x0.99) with learning rate 0.001 and 0.0005
runs_root: runs/multiworld_validation
results: docs/results/multiworld_lr
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60_validated_eps099,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, learning rate 0.001",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated + epsilon decay 0.99"}
  - {name: multi_450_egocentric_60_validated_eps099_lr5e-4,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, learning rate 0.0005",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_lr5e-4, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated_eps099 + dqn.learning_rate: 0.0005"}
