# The tabular baseline's study (issue 16 part 4): Q-learning on study seeds 100-102, 1000
# episodes, each row one change from the row it names. Rule fixed before the runs: the row
# with the highest mean training success over the three seeds is the fair baseline; within
# 1 point, the higher mean greedy success. Added after the first six runs (qlearning and
# q_target), before the other six had finished, because all six succeeded in under 1 % of
# training episodes and 0 % greedy, so both criteria tie: then the higher mean return over
# the last 100 training episodes (Figure 11's measure). The chosen row is then run on the
# report seeds 0-4.
#   scripts/experiments.py config/experiments/qlearning_study.yaml
description: Q-learning study, study seeds 100-102
runs_root: runs/qlearning_study
results: docs/results/qlearning_study
eval_episodes: 20
groups:
  - {name: qlearning, algo: study/q_xy, task: default, seeds: [100, 101, 102],
     change: "the default before this study: the paper's grid over x, y, v_L"}
  - {name: q_target, algo: study/q_target, task: default, seeds: [100, 101, 102],
     change: "qlearning plus which target is next"}
  - {name: q_relative, algo: study/q_relative, task: default, seeds: [100, 101, 102],
     change: "q_target on the target's bearing and distance instead of x, y"}
  - {name: q_target_alpha03, algo: study/q_target_alpha03, task: default, seeds: [100, 101, 102],
     change: "q_target with alpha 0.3"}
