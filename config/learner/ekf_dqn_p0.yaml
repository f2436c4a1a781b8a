# EKF-DQN(0): as EKF-DQN(1) on the EKF's filtered state s_hat_{k|k} (ekf/odom) instead of a
# prediction: the same filter, network, features and everything else, without looking ahead.
# Against EKF-DQN(1) and (2) it tells what the predictions add over the filtering alone.
extends: ekf_dqn_p1.yaml
run:
  name: ekf_dqn_p0
features:
  prediction_horizon: 0
