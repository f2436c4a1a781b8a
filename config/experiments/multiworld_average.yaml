# Does a greedy policy that averages the online network's weights make the multi-world policy
# reach 80 % on the held-out rooms seed by seed? One change (dqn.policy_average_decay: 0.9995,
# off in the recipe) on the recipe's group (epsilon x0.99, validated on ten rooms, 20
# episodes), the same six study seeds, paired by seed; that group's runs are shared (same
# runs_root, OPENBLAS_NUM_THREADS=2 as they were):
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld_average.yaml --jobs 2
#   OPENBLAS_NUM_THREADS=2 scripts/cross_world_eval.py config/experiments/multiworld_average.yaml \
#     --jobs 2 --eval-worlds generated/room_1,...,generated/room_10 \
#     --compare 'multi_450_egocentric_60_validated_eps099,multi_450_egocentric_60_validated_eps099_avg'
# Why: a better-measured pick, a larger replay and a lower learning rate (multiworld_lr.yaml)
# left the spread between seeds where it was, and neighbouring validation rounds jump by up to
# 10 of 20: the network a round validates is one sample of a policy that still moves. The
# average spans about 2000 updates (two validation intervals). Training is the recipe's
# episode for episode (the average only acts greedily), so only the rounds' networks differ.
# Rule, fixed before the runs: as multiworld_lr.yaml's, the goal counts as met by a group if
# its mean over the six seeds is >= 80 % and at least five of the six reach 80 %; the average
# joins the multi-world recipe if its mean is higher than the recipe's (86.0 %) and its count
# of seeds at >= 80 % no lower (five). Only then does it go to the report seeds 0-4
# (multiworld_report.yaml's rule: mean >= 80 % and four of five >= 80 %).
description: the multi-world recipe (epsilon x0.99) with the online network and with a moving average of its weights as the greedy policy
runs_root: runs/multiworld_validation
results: docs/results/multiworld_average
eval_episodes: 20
groups:
  - {name: multi_450_egocentric_60_validated_eps099,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, online network",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated + epsilon decay 0.99"}
  - {name: multi_450_egocentric_60_validated_eps099_avg,
     label: "60 worlds, 450 episodes, sonar, egocentric, validated, epsilon x0.99, averaged network (decay 0.9995)",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_avg, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric_60_validated_eps099 + dqn.policy_average_decay: 0.9995"}
