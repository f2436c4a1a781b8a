# make reproduce: the paper's whole experiment (Table 2, Figures 9-12) from scratch on the
# report seeds 0-4, every algorithm on the same task with its default config, each run
# trained then evaluated greedily for 20 episodes. Results: docs/results/reproduce.md.
description: the paper's Table 2 experiment on the report seeds 0-4
runs_root: runs/reproduce
results: docs/results
eval_episodes: 20
groups:
  - {name: qlearning, label: Q-learning, algo: qlearning, task: default, seeds: [0, 1, 2, 3, 4]}
  - {name: dqn, label: DQN, algo: dqn, task: default, seeds: [0, 1, 2, 3, 4]}
  - {name: ekf_dqn_p1, label: "EKF-DQN s_{k+1}", algo: ekf_dqn_p1, task: default,
     seeds: [0, 1, 2, 3, 4]}
  - {name: ekf_dqn_p2, label: "EKF-DQN s_{k+2}", algo: ekf_dqn_p2, task: default,
     seeds: [0, 1, 2, 3, 4]}
  # EKF-DQN(0), not in the paper: the EKF's filtered state, to tell prediction from filtering.
  - {name: ekf_dqn_p0, label: "EKF-DQN s_{k|k}", algo: ekf_dqn_p0, task: default,
     seeds: [0, 1, 2, 3, 4]}
