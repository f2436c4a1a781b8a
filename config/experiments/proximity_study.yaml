# Does the proximity penalty cost the mission? config/learner/study/proximity_penalty.yaml
# (0.05 a tick with a sonar range under 0.35 m) against the default it changes (ekf_dqn_p1),
# on the learning study's seeds 100-109, default task. The safety study
# (config/experiments/safety_study_default/proximity_penalty.yaml, seeds 100-104) said no by
# one count of its rule: seed 100's greedy success was 90 % (the default's seeds all >= 95 %
# there but one at 95 %); this asks whether that is typical.
#   scripts/experiments.py config/experiments/proximity_study.yaml --jobs 2
#   scripts/study_report.py config/experiments/proximity_study.yaml --against default
# Rule, fixed before the runs (the obstacle study's): the penalty passes only with no fewer
# seeds than the default at >= 50 % training success, with MA20 >= 7 by episode 60, and at
# >= 95 % greedy success. Even a pass does not make it the default now: the safety study said
# no, and a reward change moves every learning result. Seeds 0-4 are never used here.
description: the proximity penalty against the default, study seeds 100-109
runs_root: runs/proximity_study
results: docs/results/proximity_study
eval_episodes: 20
groups:
  - {name: default, label: "default (ekf_dqn_p1)", algo: ekf_dqn_p1, task: default,
     seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "today's EKF-DQN(1)"}
  - {name: proximity_penalty, label: "proximity penalty", algo: study/proximity_penalty,
     task: default, seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "0.05 a tick with a sonar range under 0.35 m"}
