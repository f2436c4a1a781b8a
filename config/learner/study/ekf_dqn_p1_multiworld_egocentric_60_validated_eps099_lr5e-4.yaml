# One change on ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml: Adam's learning
# rate 0.0005 instead of the paper's 0.001. A better-measured pick of the network (40
# episodes, twenty rooms) and a larger replay left the spread between seeds on the held-out
# rooms where it was (docs/results/multiworld_validation_rooms20/,
# docs/results/multiworld_replay/), and the validation rounds jump by 5-11 of 20 between
# neighbouring rounds: the networks themselves move. The recipe already has a target network,
# Double DQN and a Huber loss (dqn.yaml); smaller steps are the next damper.
# docs/results/multiworld_lr/.
extends: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099.yaml
run:
  name: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_lr5e-4
dqn:
  learning_rate: 0.0005
