# One change on ekf_dqn_p1_multiworld_egocentric_60_validated.yaml: epsilon x0.99 per
# episode instead of x0.97. The track's schedule was made for 150 episodes (0.01 from episode
# 151); these runs have 450, so with x0.97 two thirds of them explore at the floor. x0.99
# stretches the same schedule over 450 episodes (0.22 at episode 150, 0.01 from 459), more
# exploration for the sixty rooms. docs/results/multiworld_n_step/.
extends: ekf_dqn_p1_multiworld_egocentric_60_validated.yaml
run:
  name: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099
epsilon:
  decay: 0.99
