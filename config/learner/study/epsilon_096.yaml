# Default EKF-DQN(1) with epsilon x0.96 per episode (0.13 at episode 50).
extends: ../ekf_dqn_p1.yaml
epsilon: {decay: 0.96}
