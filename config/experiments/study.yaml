# The learning study (docs/results/learning_study.md): EKF-DQN(1) on study seeds 100-102,
# 150 episodes, each row one change against the default (config/learner/ekf_dqn_p1.yaml on
# task default) or one step up the ladder from the paper's literal configuration.
# Seeds 0-4 are the report seeds (reproduce.yaml) and are never used here.
#   scripts/experiments.py config/experiments/study.yaml   (make study)
description: learning study, EKF-DQN(1) unless the row says DQN, study seeds 100-102
runs_root: runs/study
results: docs/results
eval_episodes: 20
groups:
  - {name: default, algo: ekf_dqn_p1, task: default, seeds: [100, 101, 102],
     change: "the default: every change below together"}
  - {name: default_dqn, algo: dqn, task: default, seeds: [100, 101, 102],
     change: "DQN on the measured state, otherwise the default"}
  - {name: no_target_relative, algo: study/no_target_relative, task: default, seeds: [100, 101, 102],
     change: "default without the target bearing and distance features"}
  - {name: no_heading_target, algo: study/no_heading_target, task: default, seeds: [100, 101, 102],
     change: "default without heading and next-target one-hot"}
  - {name: paper_state, algo: study/paper_state, task: default, seeds: [100, 101, 102],
     change: "default on Eq. 11's state only (no added feature)"}
  - {name: no_gamma, algo: study/no_gamma, task: default, seeds: [100, 101, 102],
     change: "default with gamma 0.95 (paper)"}
  - {name: no_epsilon, algo: study/no_epsilon, task: default, seeds: [100, 101, 102],
     change: "default with epsilon x0.995 per episode (paper)"}
  - {name: epsilon_per_step, algo: study/epsilon_per_step, task: default, seeds: [100, 101, 102],
     change: "default with epsilon x0.995 per training step"}
  - {name: no_stabilisers, algo: study/no_stabilisers, task: default, seeds: [100, 101, 102],
     change: "default without target network, Double DQN, Huber (paper)"}
  - {name: per_episode_updates, algo: study/per_episode_updates, task: default, seeds: [100, 101, 102],
     change: "default with 100 updates after each episode (Algorithm 1) instead of 1 per step"}
  - {name: ladder_tick, algo: paper/ekf_dqn_p1, task: default, seeds: [100, 101, 102],
     change: "ladder 1: the paper's EKF-DQN(1) on the 0.5 s tick"}
  - {name: ladder_gamma, algo: study/ladder_gamma, task: default, seeds: [100, 101, 102],
     change: "ladder 2: + gamma 0.99"}
  - {name: ladder_epsilon, algo: study/ladder_epsilon, task: default, seeds: [100, 101, 102],
     change: "ladder 3: + epsilon x0.97 per episode"}
  - {name: ladder_stabilisers, algo: study/ladder_stabilisers, task: default, seeds: [100, 101, 102],
     change: "ladder 4: + target network, Double DQN, Huber"}
  - {name: ladder_heading_target, algo: study/ladder_heading_target, task: default, seeds: [100, 101, 102],
     change: "ladder 5: + heading and next-target one-hot"}
  - {name: ladder_target_relative, algo: study/ladder_target_relative, task: default,
     seeds: [100, 101, 102], change: "ladder 6: + target bearing and distance (default, fixed start)"}
  - {name: no_tick, algo: ekf_dqn_p1, task: paper, seeds: [100, 101, 102],
     change: "default on the paper's 0.1 s tick (task paper)"}
  - {name: paper_state_no_tick, algo: study/paper_state, task: paper, seeds: [100, 101, 102],
     change: "Eq. 11's state on the 0.1 s tick (factorial with the two rows above)"}
  - {name: paper, algo: paper/ekf_dqn_p1, task: paper, seeds: [100, 101, 102],
     change: "ladder 0: the paper's EKF-DQN(1) literally, 0.1 s tick"}
  - {name: epsilon_095, algo: study/epsilon_095, task: default, seeds: [100, 101, 102],
     change: "default with epsilon x0.95 per episode"}
  - {name: dqn_precise_gps, algo: dqn, task: default_precise_gps, seeds: [100, 101, 102],
     change: "DQN (measured state) with a GPS of sigma 0.05 m instead of 0.25 m"}
  - {name: epsilon_096, algo: study/epsilon_096, task: default, seeds: [100, 101, 102],
     change: "default with epsilon x0.96 per episode"}
  - {name: two_updates_per_step, algo: study/two_updates_per_step, task: default,
     seeds: [100, 101, 102], change: "default with 2 gradient steps per tick instead of 1"}
  - {name: exact_initialpose, algo: ekf_dqn_p1, task: default_exact_initialpose,
     seeds: [100, 101, 102], change: "start from truth: initialpose the exact start (the default before initialpose_noise)"}
  - {name: exact_initialpose_dqn, algo: dqn, task: default_exact_initialpose,
     seeds: [100, 101, 102], change: "DQN, start from truth (exact initialpose)"}
  - {name: ekf_dqn_p0, algo: ekf_dqn_p0, task: default, seeds: [100, 101, 102],
     change: "EKF-DQN(0): the EKF's filtered state, no prediction"}
  - {name: ekf_dqn_p2, algo: ekf_dqn_p2, task: default, seeds: [100, 101, 102],
     change: "EKF-DQN(2): the two-step-ahead prediction"}
  - {name: ekf_dqn_p3, algo: ekf_dqn_p3, task: default, seeds: [100, 101, 102],
     change: "EKF-DQN(3): the three-step-ahead prediction"}
