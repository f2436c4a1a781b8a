# Does validating on twenty rooms instead of ten make the multi-world pick reach 80 % on the
# held-out rooms seed by seed? One change (validation.worlds: rooms 182-201, 40 episodes, each
# room twice) on multiworld_validation40.yaml's 40-episode group; against the recipe's
# 20-episode group (ten rooms, each twice) it doubles the rooms at the same two starts per
# room. Same six study seeds, paired by seed; the earlier groups' runs are shared (same
# runs_root, OPENBLAS_NUM_THREADS=2 as they were):
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_validation_rooms20.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_validation_rooms20.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10 --compare \
#     'multi_450_egocentric_60_validated_eps099,multi_450_egocentric_60_validated_eps099_rooms20;multi_450_egocentric_60_validated_eps099_val40,multi_450_egocentric_60_validated_eps099_rooms20'
# Why: 40 episodes on the same ten rooms did not help (83.3 % against 86.0 %); seed 100's
# round at 39 of 40 there reached 71.5 % on the held-out rooms.
# Rule, fixed before the runs: as multiworld_n_step.yaml's, the goal counts as met by a group
# if its mean over the six seeds is >= 80 % and at least five of the six reach 80 %; twenty
# validation rooms replace ten in the multi-world recipe if their mean is higher than the
# 20-episode group's (86.0 %) and their count of seeds at >= 80 % no lower (five). Only then
# does the recipe go to the report seeds 0-4 (multiworld_report.yaml's rule: mean >= 80 % and
# at least four of five >= 80 %).
# Outcome (docs/results/multiworld_validation_rooms20/cross_world.md): 85.5 +- 7.8 % on the
# held-out rooms (92, 85.5, 85, 72, 86, 92.5 %), five of six seeds >= 80 %, against 86.0 +- 5.6 %
# (-0.5 points, paired p = 0.92) and 83.3 % with 40 episodes on ten rooms: it meets the goal
# on these seeds but its mean is not higher, so it is not taken and does not go to the
# report seeds. Which seeds gain moves: seed 0
# 76.5 -> 92 %, seed 102 92.5 -> 72 %.
description: the multi-world recipe (epsilon x0.99) validated on ten rooms (20 and 40 episodes) and on twenty (40)
runs_root: runs/multiworld_validation
results: docs/results/multiworld_validation_rooms20
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60_validated_eps099,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated on 10 rooms (20 episodes), epsilon x0.99",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated + epsilon decay 0.99"}
  - {name: multi_450_egocentric_60_validated_eps099_val40,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated on 10 rooms (40 episodes), epsilon x0.99",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_val40, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated_eps099 + validation.episodes: 40"}
  - {name: multi_450_egocentric_60_validated_eps099_rooms20,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated on 20 rooms (40 episodes), epsilon x0.99",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_rooms20, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated_eps099_val40 + validation.worlds: rooms 182-201"}
