# EKF-DQN(1), the project's default (make run): DQN (dqn.yaml) on the EKF's one-step-ahead
# prediction s_hat_{k+1|k} instead of the measured state (Algorithm 1, with dqn.yaml's 3-step
# returns: the replay holds (s_hat_{k+1|k}, a_k, r_{k+1} + g r_{k+2} + g^2 r_{k+3},
# s_hat_{k+4|k+3}, done)). Nothing else differs from dqn.yaml.
extends: dqn.yaml
algorithm: ekf_dqn
run:
  name: ekf_dqn_p1
features:
  source: ekf_prediction
  prediction_horizon: 1
