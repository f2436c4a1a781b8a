# The default recipe handing on its final network, as before validation became the default
# (the "final" group of validation_study.yaml).
extends: ../ekf_dqn_p1.yaml
run:
  name: final_network
validation:
  every: 0
