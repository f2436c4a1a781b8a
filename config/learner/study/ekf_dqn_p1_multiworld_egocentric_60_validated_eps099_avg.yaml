# One change on ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml: the greedy policy
# is a moving average of the online network's weights (decay 0.9995 per update, so it spans
# about 2000 updates, two validation intervals of ~1000 updates: 10 episodes of ~100 steps).
# Validation rounds, selected.pt and evaluation drive the average; training explores and
# learns with the online network exactly as the recipe does. A better-measured pick, a larger
# replay and a lower learning rate left the spread between seeds on the held-out rooms where
# it was, and neighbouring validation rounds jump by up to 10 of 20: each round's network is
# one sample of a policy that still moves. docs/results/multiworld_average/.
extends: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml
run:
  name: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_avg
dqn:
  policy_average_decay: 0.9995
