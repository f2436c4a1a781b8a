# One change on ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml: 40 greedy episodes
# per validation round instead of 20 (each of the ten validation rooms four times instead of
# twice). With 20, a round's success moves by 5-11 of 20 from one round to the next, and the
# best of 19 rounds is partly the luckiest one: seed 2's pick scored 18 of 20 there and 62 %
# on the held-out rooms. Twice the episodes halve the variance of each round's score, so the
# pick should follow the network more than the draw. docs/results/multiworld_validation40/.
extends: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml
run:
  name: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_val40
validation:
  episodes: 40
