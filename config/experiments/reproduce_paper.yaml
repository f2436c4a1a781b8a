# make reproduce-paper: the same experiment as reproduce.yaml with the paper's literal
# configurations (config/learner/paper/, task paper: 0.1 s tick, Eq. 11's state, gamma 0.95,
# epsilon x0.995 per episode, no target network), on the same report seeds 0-4. EKF-DQN(2)
# is left out: on the 0.1 s tick a run takes 3-10 min here, and EKF-DQN(1) already shows
# what the literal configuration learns (docs/results/learning_study.md, row paper).
# Results: docs/results/paper_config/reproduce.md.
description: the paper's literal configuration on the report seeds 0-4
runs_root: runs/reproduce_paper
results: docs/results/paper_config
eval_episodes: 20
groups:
  - {name: qlearning, label: Q-learning, algo: paper/qlearning, task: paper, seeds: [0, 1, 2, 3, 4]}
  - {name: dqn, label: DQN, algo: paper/dqn, task: paper, seeds: [0, 1, 2, 3, 4]}
  - {name: ekf_dqn_p1, label: "EKF-DQN s_{k+1}", algo: paper/ekf_dqn_p1, task: paper,
     seeds: [0, 1, 2, 3, 4]}
