# Ladder step: the paper's EKF-DQN(1) + gamma 0.99 (run on task default).
extends: ../paper/ekf_dqn_p1.yaml
learning: {gamma: 0.99}
