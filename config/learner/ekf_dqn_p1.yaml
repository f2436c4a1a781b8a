# EKF-DQN(1), the project's default (make run): DQN (dqn.yaml) on the EKF's one-step-ahead
# prediction s_hat_{k+1|k} instead of the measured state (Algorithm 1; replay holds
# (s_hat_{k+1|k}, a_k, r, s_hat_{k+2|k+1}, done)). Nothing else differs from dqn.yaml.
extends: dqn.yaml
algorithm: ekf_dqn
run:
  name: ekf_dqn_p1
features:
  source: ekf_prediction
  prediction_horizon: 1
