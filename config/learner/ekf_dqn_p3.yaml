# EKF-DQN(3): as EKF-DQN(1) with the three-step-ahead prediction s_hat_{k+3|k} (the learning
# study's longest horizon; the stack's EKF predicts 3 ticks ahead, config/ekf.yaml).
extends: ekf_dqn_p1.yaml
run:
  name: ekf_dqn_p3
features:
  prediction_horizon: 3
