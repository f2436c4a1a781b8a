# Default EKF-DQN(1) without the heading and next-target one-hot features.
extends: ../ekf_dqn_p1.yaml
features: {heading: false, target_one_hot: false}
