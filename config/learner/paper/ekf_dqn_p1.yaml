# EKF-DQN(1): the DQN learns on the EKF's one-step-ahead prediction s_hat_{k+1|k}
# (Algorithm 1; replay holds (s_hat_{k+1|k}, a_k, r, s_hat_{k+2|k+1}, done)).
extends: dqn.yaml
algorithm: ekf_dqn
run:
  name: ekf_dqn_p1
features:
  source: ekf_prediction
  prediction_horizon: 1
