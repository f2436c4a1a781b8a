# Default EKF-DQN(1) with epsilon x0.96 per episode (0.13 at episode 50).
extends: ../ekf_dqn_p1.yaml
epsilon: {decay: 0.96}
# One-step returns (dqn.n_step: 1), the default when its study ran, so the study
# reproduces after dqn.yaml took 3-step returns from the obstacle study.
dqn:
  n_step: 1
# Without the sonar in the state (features.sonar: false), the default when its study ran.
features:
  sonar: false
