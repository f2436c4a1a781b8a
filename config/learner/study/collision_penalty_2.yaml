# Default EKF-DQN(1) with a collision (wall, obstacle or person) costing 2 instead of Eq. 10's
# 1: two targets and a contact with the man beside the third then return less than stopping
# short of him, so the shortcut past him stops being a cheap local optimum.
extends: ../ekf_dqn_p1.yaml
run:
  name: collision_penalty_2
reward:
  collision_penalty: 2.0
# Keeps one-step returns (dqn.n_step: 1), the default when this study ran, so the study
# reproduces after dqn.yaml took 3-step returns from it.
dqn:
  n_step: 1
# Without the sonar in the state (features.sonar: false), the default when its study ran.
features:
  sonar: false
