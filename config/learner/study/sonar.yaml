# Default EKF-DQN(1) with the sonar ring's 16 ranges in the state (features.sonar): the man
# standing beside the black target and the walls become visible to the network, instead of
# being places it must learn from the penalty at (x, y) alone.
extends: ../ekf_dqn_p1.yaml
run:
  name: sonar
features:
  sonar: true
# Keeps one-step returns (dqn.n_step: 1), the default when this study ran, so the study
# reproduces after dqn.yaml took 3-step returns from it.
dqn:
  n_step: 1
