# Default EKF-DQN(1) with the paper's epsilon decay, 0.995 per episode.
extends: ../ekf_dqn_p1.yaml
epsilon: {decay: 0.995}
