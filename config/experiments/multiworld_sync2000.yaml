# Does a slower target network make the multi-world policy reach 80 % on the held-out rooms
# seed by seed? One change (dqn.target_sync_every: 2000 instead of 500) on the recipe's group
# (epsilon x0.99, validated on ten rooms, 20 episodes), the same six study seeds, paired by
# seed; that group's runs are shared (same runs_root, OPENBLAS_NUM_THREADS=2 as they were):
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_sync2000.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_sync2000.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10 \
#     --compare 'multi_450_egocentric_60_validated_eps099,multi_450_egocentric_60_validated_eps099_sync2000'
# Why: a better-measured pick, a larger replay and a lower learning rate (multiworld_lr.yaml)
# left the spread between seeds where it was; a slower-moving target is the variance damper
# the recipe has a knob for (it has a target network, Double DQN and a Huber loss already).
# Rule, fixed before the runs: as multiworld_lr.yaml's, the goal counts as met by a group if
# its mean over the six seeds is >= 80 % and at least five of the six reach 80 %; the slower
# sync joins the multi-world recipe if its mean is higher than the recipe's (86.0 %) and its
# count of seeds at >= 80 % no lower (five). Only then does it go to the report seeds 0-4
# (multiworld_report.yaml's rule: mean >= 80 % and four of five >= 80 %).
# Outcome (docs/results/multiworld_sync2000/cross_world.md): 94.8 +- 4.2 % on the held-out
# rooms (91.5, 90.5, 98.5, 99.5, 91.5, 97 %), six of six seeds >= 80 %, +8.8 points (paired
# p = 0.002): taken; on the report seeds in multiworld_report_sync2000.yaml.
description: the multi-world recipe (epsilon x0.99) with the target network synced every 500 and 2000 updates
runs_root: runs/multiworld_validation
results: docs/results/multiworld_sync2000
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60_validated_eps099,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, target sync 500",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated + epsilon decay 0.99"}
  - {name: multi_450_egocentric_60_validated_eps099_sync2000,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, target sync 2000",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_sync2000, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated_eps099 + dqn.target_sync_every: 2000"}
