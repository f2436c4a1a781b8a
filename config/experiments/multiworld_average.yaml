# Does a greedy policy that averages the online network's weights make the multi-world policy
# better on the held-out rooms? One change (dqn.policy_average_decay: 0.9995, off in the
# recipe) on the recipe as multiworld_sync2000.yaml left it (epsilon x0.99, validated on ten
# rooms, 20 episodes, target sync 2000), the same six study seeds, paired by seed; that
# group's runs are shared (same runs_root, OPENBLAS_NUM_THREADS=2 as they were):
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_average.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_average.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10 \
#     --compare 'multi_450_egocentric_60_validated_eps099_sync2000,multi_450_egocentric_60_validated_eps099_sync2000_avg'
# Why: the network a validation round scores is one sample of a policy that still moves; the
# slower target sync made the samples steadier and better (multiworld_sync2000.yaml), and an
# average over about 2000 updates (two validation intervals) is the other damper. Training is
# the recipe's episode for episode (the average only acts greedily), so only the rounds'
# networks differ.
# Rule, fixed before the runs: the average joins the multi-world recipe if its mean over the
# six seeds is higher than the recipe's (94.8 %) and its count of seeds at >= 80 % no lower
# (six). Only then does it go to the report seeds 0-4.
# Outcome (docs/results/multiworld_average/cross_world.md, validation_rounds.md): 92.2 +- 6.6 %
# on the held-out rooms (82.5, 90, 97.5, 99, 88.5, 95.5 %), six of six seeds >= 80 %, -2.6
# points (paired p = 0.11): not taken, not run on the report seeds. Training was the recipe's
# in 6 of 6 seeds; the averaged rounds were steadier (1.5 of 20 between rounds against 2.4)
# and scored higher on the validation rooms (17.6 against 16.7 from episode 200).
description: the multi-world recipe (epsilon x0.99, target sync 2000) with the online network and with a moving average of its weights as the greedy policy
runs_root: runs/multiworld_validation
results: docs/results/multiworld_average
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60_validated_eps099_sync2000,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, target sync 2000, online network",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_sync2000, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated_eps099 + dqn.target_sync_every: 2000"}
  - {name: multi_450_egocentric_60_validated_eps099_sync2000_avg,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, target sync 2000, averaged network (decay 0.9995)",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_sync2000_avg, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated_eps099_sync2000 + dqn.policy_average_decay: 0.9995"}
