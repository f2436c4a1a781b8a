# Default EKF-DQN(1) with 3-step returns (dqn.n_step): a contact's penalty reaches the state
# three ticks (1.5 s) before it in one update instead of three, i.e. where a turn can still
# miss the man beside the black target.
extends: ../ekf_dqn_p1.yaml
run:
  name: n_step_3
dqn:
  n_step: 3
# Without the sonar in the state (features.sonar: false), the default when its study ran.
features:
  sonar: false
