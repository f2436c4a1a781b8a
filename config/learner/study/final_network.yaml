# The default recipe handing on its final network, as before validation became the default
# (the "final" group of validation_study.yaml).
extends: ../ekf_dqn_p1.yaml
run:
  name: final_network
validation:
  every: 0
# One-step returns (dqn.n_step: 1), the default when its study ran, so the study
# reproduces after dqn.yaml took 3-step returns from the obstacle study.
dqn:
  n_step: 1
# Without the sonar in the state (features.sonar: false), the default when its study ran.
features:
  sonar: false
