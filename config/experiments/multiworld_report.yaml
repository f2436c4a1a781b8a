# Issue 16's multi-world goal (greedy >= 80 % on held-out worlds) on the report seeds 0-4,
# with the recipe multiworld_n_step.yaml chose on seeds 0 and 100-104: the validated
# sixty-room policy with epsilon x0.99 per episode. Seed 0's run is the one of that spec
# (same group, same runs_root). Run with OPENBLAS_NUM_THREADS=2, as that spec was:
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_report.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_report.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10
# Rule, fixed before the runs of seeds 1-4: the goal is met on the report seeds if the mean
# over the five seeds is >= 80 % and at least four of the five reach 80 % (at most one seed
# below, as multiworld_n_step.yaml's rule allows one of six).
# Outcome (docs/results/multiworld_report/cross_world.md): 81.2 +- 16.6 % on the held-out
# rooms (76.5, 87.5, 62, 98, 82 %), three of five seeds at 80 %: the mean meets the goal,
# the seed count does not.
description: the multi-world recipe (sixty rooms, egocentric, validated, epsilon x0.99) on the report seeds
runs_root: runs/multiworld_validation
results: docs/results/multiworld_report
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60_validated_eps099,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099, task: default,
     seeds: [0, 1, 2, 3, 4],
     episodes: 450, change: "multi_450_egocentric_60_validated + epsilon decay 0.99"}
