# Does a larger replay memory make the multi-world policy reach 80 % on the held-out rooms seed
# by seed? One change (dqn.replay_capacity: 24000 instead of 6000) on the recipe's group
# (epsilon x0.99, validated on ten rooms, 20 episodes), the same six study seeds, paired by
# seed; that group's runs are shared (same runs_root, OPENBLAS_NUM_THREADS=2 as they were):
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_replay.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_replay.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10 \
#     --compare 'multi_450_egocentric_60_validated_eps099,multi_450_egocentric_60_validated_eps099_replay24k'
# Why: a less noisy pick of the network did not help (multiworld_validation40.yaml,
# multiworld_validation_rooms20.yaml), so the spread may be in the networks themselves; with
# 6,000 transitions the replay holds only the last 50-60 of 450 episodes across sixty rooms.
# Rule, fixed before the runs: as multiworld_n_step.yaml's, the goal counts as met by a group
# if its mean over the six seeds is >= 80 % and at least five of the six reach 80 %; the larger
# replay replaces 6,000 in the multi-world recipe if its mean is higher than the recipe's
# (86.0 %) and its count of seeds at >= 80 % no lower (five). Only then does it go to the
# report seeds 0-4 (multiworld_report.yaml's rule: mean >= 80 % and four of five >= 80 %).
# Outcome (docs/results/multiworld_replay/cross_world.md): 85.5 +- 13.5 % on the held-out
# rooms (62, 99, 81, 88, 92, 91 %), five of six seeds >= 80 %, against 86.0 +- 5.6 % (-0.5
# points, paired p = 0.91): it meets the goal on these seeds but its mean is not higher, so it
# is not taken and does not go to the report seeds. Training success rises to 52-57 % from
# 43-50 %.
description: the multi-world recipe (epsilon x0.99) with a replay of 6,000 and of 24,000 transitions
runs_root: runs/multiworld_validation
results: docs/results/multiworld_replay
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60_validated_eps099,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, replay 6,000",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated + epsilon decay 0.99"}
  - {name: multi_450_egocentric_60_validated_eps099_replay24k,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, replay 24,000",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_replay24k, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated_eps099 + dqn.replay_capacity: 24000"}
