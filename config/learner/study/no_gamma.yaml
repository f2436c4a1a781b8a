# Default EKF-DQN(1) with the paper's gamma 0.95.
extends: ../ekf_dqn_p1.yaml
learning: {gamma: 0.95}
