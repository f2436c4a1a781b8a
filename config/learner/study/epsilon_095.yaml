# Default EKF-DQN(1) with a faster epsilon decay, 0.95 per episode (0.08 at episode 50).
extends: ../ekf_dqn_p1.yaml
epsilon: {decay: 0.95}
