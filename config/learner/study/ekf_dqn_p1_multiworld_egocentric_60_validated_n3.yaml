# One change on ekf_dqn_p1_multiworld_egocentric_60_validated.yaml: 3-step returns
# (dqn.n_step: 3), the track's default since the obstacle study. The multi-world runs had
# one-step returns because they came first; on the track, 3-step returns lifted training
# success by 13 points and made every study seed reach MA20 >= 7 by episode 60.
# docs/results/multiworld_n_step/.
extends: ekf_dqn_p1_multiworld_egocentric_60_validated.yaml
run:
  name: ekf_dqn_p1_multiworld_egocentric_60_validated_n3
dqn:
  n_step: 3
