# One change on ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_sync2000.yaml: the greedy
# policy is a moving average of the online network's weights (decay 0.9995 per update, so it
# spans about 2000 updates, two validation intervals of ~1000 updates: 10 episodes of ~100
# steps). Validation rounds, selected.pt and evaluation drive the average; training explores
# and learns with the online network exactly as without it. The slower target sync made the
# networks steadier (round-to-round jumps of the validation score 2.4 of 20 on average
# against 3.1) and better; averaging is the other damper on a network that still moves.
# docs/results/multiworld_average/.
extends: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_sync2000.yaml
run:
  name: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_sync2000_avg
dqn:
  policy_average_decay: 0.9995
