# Does choosing the multi-world policy by validation on rooms of its own raise its greedy
# success on the held-out rooms? The sixty-room group of multiworld.yaml as it was (the final
# network) and the same runs with validation rounds on rooms 192-201
# (config/learner/study/ekf_dqn_p1_multiworld_egocentric_60_validated.yaml). Training is the
# same episode for episode, so the groups differ only in the network evaluated. Run with
# OPENBLAS_NUM_THREADS=2, as multiworld.yaml's groups were, so the first group reproduces
# their sixty-room rows:
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_validation.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_validation.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10 \
#     --compare 'multi_450_egocentric_60,multi_450_egocentric_60_validated'
description: the sixty-room policy, final network against the one validated on rooms 192-201
runs_root: runs/multiworld_validation
results: docs/results/multiworld_validation
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60, label: "60 worlds, 450 episodes, sonar, egocentric",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric, training_worlds: rooms 101-160"}
  - {name: multi_450_egocentric_60_validated,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated on rooms 192-201",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60 + validation on rooms 192-201"}
