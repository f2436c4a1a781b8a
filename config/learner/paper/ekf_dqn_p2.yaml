# EKF-DQN(2): as EKF-DQN(1) with the two-step-ahead prediction s_hat_{k+2|k}.
extends: ekf_dqn_p1.yaml
run:
  name: ekf_dqn_p2
features:
  prediction_horizon: 2
