# Issue 16's multi-world goal (greedy >= 80 % on held-out worlds) on the report seeds 0-4,
# with the change multiworld_sync2000.yaml took on seeds 0 and 100-104 (the target network
# synced every 2000 updates instead of 500: 94.8 +- 4.2 % against 86.0 +- 5.6 %, six of six
# seeds at 80 %). The recipe's report runs (multiworld_report.yaml) are the paired baseline;
# seed 0's runs of both groups are shared with the study specs (same runs_root). Run with
# OPENBLAS_NUM_THREADS=2, as those were:
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_report_sync2000.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_report_sync2000.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10 \
#     --compare 'multi_450_egocentric_60_validated_eps099,multi_450_egocentric_60_validated_eps099_sync2000'
# Rule, fixed before the runs of seeds 1-4, as multiworld_report.yaml's: the goal is met on
# the report seeds if the mean over the five seeds is >= 80 % and at least four of the five
# reach 80 %.
# Outcome (docs/results/multiworld_report_sync2000/cross_world.md): 88.2 +- 8.7 % on the
# held-out rooms (91.5, 90.5, 76, 89.5, 93.5 %), four of five seeds >= 80 %: the goal is met;
# +7.0 points on the recipe's report runs (81.2 +- 16.6 %, three of five), paired p = 0.19.
description: the multi-world recipe on the report seeds, target network synced every 500 and 2000 updates
runs_root: runs/multiworld_validation
results: docs/results/multiworld_report_sync2000
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60_validated_eps099,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, target sync 500",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099, task: default,
     seeds: [0, 1, 2, 3, 4],
     episodes: 450, change: "multi_450_egocentric_60_validated + epsilon decay 0.99"}
  - {name: multi_450_egocentric_60_validated_eps099_sync2000,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, target sync 2000",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_sync2000, task: default,
     seeds: [0, 1, 2, 3, 4],
     episodes: 450, change: "multi_450_egocentric_60_validated_eps099 + dqn.target_sync_every: 2000"}
