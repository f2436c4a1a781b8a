# Does a less noisy validation pick make the multi-world policy reach 80 % on the held-out
# rooms seed by seed? One change (validation.episodes: 40) on multiworld_n_step.yaml's chosen
# group (epsilon x0.99), the same six study seeds, so the test is paired by seed. That group's
# runs are shared (same runs_root, OPENBLAS_NUM_THREADS=2 as they were):
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_validation40.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_validation40.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10 \
#     --compare 'multi_450_egocentric_60_validated_eps099,multi_450_egocentric_60_validated_eps099_val40'
# Why: on the report seeds (multiworld_report.yaml) the recipe's mean met the goal (81.2 %)
# but two of five seeds did not, and the validation rounds' scores jump by 5-11 of 20 between
# neighbouring rounds, so the best round is partly the luckiest draw.
# Rule, fixed before the runs: as multiworld_n_step.yaml's, the goal counts as met by a group
# if its mean over the six seeds is >= 80 % and at least five of the six seeds reach 80 %;
# 40 validation episodes replace 20 in the multi-world recipe if their mean is higher and
# their count of seeds at >= 80 % no lower. Only then does the recipe go to the report seeds
# 0-4 again (multiworld_report.yaml's rule: mean >= 80 % and at least four of five >= 80 %).
# Outcome (docs/results/multiworld_validation40/cross_world.md): 83.3 +- 8.2 % on the held-out
# rooms (76.5, 71.5, 85, 92.5, 86, 88.5 %), four of six seeds >= 80 %, against 86.0 +- 5.6 %
# and five of six with 20 episodes: -2.7 points (paired p = 0.31). The change is not taken and
# does not go to the report seeds. Training is the same episode for episode in 6 of 6 seeds.
description: the multi-world recipe (epsilon x0.99) with 20 and with 40 episodes per validation round
runs_root: runs/multiworld_validation
results: docs/results/multiworld_validation40
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60_validated_eps099,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated (20 episodes), epsilon x0.99",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated + epsilon decay 0.99"}
  - {name: multi_450_egocentric_60_validated_eps099_val40,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated (40 episodes), epsilon x0.99",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_val40, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated_eps099 + validation.episodes: 40"}
