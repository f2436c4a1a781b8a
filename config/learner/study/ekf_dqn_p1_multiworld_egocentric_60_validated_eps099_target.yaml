# One change on ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml: a separate target
# network (synced every 500 updates, the learner's default) instead of the paper's bootstrap
# from the network being trained. Neither a better-measured pick (40 episodes, twenty rooms)
# nor a larger replay narrowed the spread between seeds on the held-out rooms
# (docs/results/multiworld_validation_rooms20/, docs/results/multiworld_replay/), and the
# validation rounds jump by 5-11 of 20 between neighbouring rounds: the networks themselves
# move. A target network is DQN's usual damper of that. docs/results/multiworld_target/.
extends: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml
run:
  name: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_target
dqn:
  target_network: true
