# 3-step returns (today's default, as n_step_3.yaml) with the sonar ring's 16 ranges in the
# state (features.sonar): one change on the default, asked because its lowest seeds still end
# their episodes on the man beside the black target, which the sonar can see.
extends: n_step_3.yaml
run:
  name: n_step_3_sonar
features:
  sonar: true
