# One change on ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml: a replay memory of
# 24,000 transitions instead of the paper's 6,000. On sixty rooms, 6,000 transitions are the
# last 50-60 episodes, so the network trains only on the rooms it drove lately and may forget
# the others; the validation rounds' scores jump by 5-11 of 20 between neighbouring rounds,
# and a better measurement of them (40 episodes, twenty rooms) did not pick better networks
# (docs/results/multiworld_validation_rooms20/). 24,000 hold about the last 200 episodes.
# docs/results/multiworld_replay/.
extends: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml
run:
  name: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_replay24k
dqn:
  replay_capacity: 24000
