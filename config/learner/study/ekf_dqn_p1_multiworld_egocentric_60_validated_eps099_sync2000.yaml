# One change on ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml: the target network
# is synced every 2000 updates instead of every 500. A better-measured pick of the network,
# a larger replay and a lower learning rate left the spread between seeds on the held-out
# rooms where it was (docs/results/multiworld_validation_rooms20/, multiworld_replay/,
# multiworld_lr/); a target that moves four times more slowly is the damper left that the
# recipe has a knob for. docs/results/multiworld_sync2000/.
extends: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml
run:
  name: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_sync2000
dqn:
  target_sync_every: 2000
