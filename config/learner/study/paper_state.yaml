# Default EKF-DQN(1) on Eq. 11's state alone: [x, y, v, omega], no added feature.
extends: ../ekf_dqn_p1.yaml
features: {heading: false, target_one_hot: false, target_relative: false}
