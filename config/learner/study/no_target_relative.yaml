# Default EKF-DQN(1) without the target bearing and distance features.
extends: ../ekf_dqn_p1.yaml
features: {target_relative: false}
