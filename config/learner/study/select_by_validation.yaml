# One change on the default as it was before validation became the default (ekf_dqn_p1.yaml
# with validation.every 0): greedy validation rounds during training and the best round's
# network as the run's policy (validation.py; the rule is fixed there). Rounds after episode
# 50 (MA20 first reaches 7 near episode 55 on the study seeds), every 10 episodes, and after
# the last: 11 rounds of 10 greedy episodes. These are the values dqn.yaml now holds.
extends: ../ekf_dqn_p1.yaml
run:
  name: select_by_validation
validation:
  every: 10
  start: 50
  episodes: 10
# One-step returns (dqn.n_step: 1), the default of every study that compares with this
# file (validation, epsilon and obstacle studies), so they reproduce after dqn.yaml took
# 3-step returns from the obstacle study.
dqn:
  n_step: 1
# Without the sonar in the state (features.sonar: false), the default when its study ran.
features:
  sonar: false
