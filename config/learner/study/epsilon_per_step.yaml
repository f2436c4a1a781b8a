# Default EKF-DQN(1) with Table 1's 0.995 read per training step (Keras DQN style).
extends: ../ekf_dqn_p1.yaml
epsilon: {decay: 0.995, per: step}
