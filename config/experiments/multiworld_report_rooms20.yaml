# Issue 16's multi-world goal (greedy >= 80 % on held-out worlds) on the report seeds 0-4,
# with validation on twenty rooms (multiworld_validation_rooms20.yaml), the change on the
# recipe multiworld_report.yaml ran. Run only if that spec's rule takes the change on the
# study seeds. Training is the same as multiworld_report.yaml's, episode for episode
# (validation rounds learn nothing and draw from reset seeds of their own); only the round
# the run hands on can differ. Seed 0's run is the one of multiworld_validation_rooms20.yaml.
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_report_rooms20.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_report_rooms20.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10 \
#     --compare 'multi_450_egocentric_60_validated_eps099,multi_450_egocentric_60_validated_eps099_rooms20'
# Rule, fixed before the runs of seeds 1-4 (multiworld_report.yaml's): the goal is met on the
# report seeds if the mean over the five seeds is >= 80 % and at least four of the five
# reach 80 %.
description: the multi-world recipe validated on twenty rooms, on the report seeds
runs_root: runs/multiworld_validation
results: docs/results/multiworld_report_rooms20
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60_validated_eps099,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated on 10 rooms (20 episodes), epsilon x0.99",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099, task: default,
     seeds: [0, 1, 2, 3, 4],
     episodes: 450, change: "multi_450_egocentric_60_validated + epsilon decay 0.99"}
  - {name: multi_450_egocentric_60_validated_eps099_rooms20,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated on 20 rooms (40 episodes), epsilon x0.99",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_rooms20, task: default,
     seeds: [0, 1, 2, 3, 4],
     episodes: 450, change: "multi_450_egocentric_60_validated_eps099_val40 + validation.worlds: rooms 182-201"}
