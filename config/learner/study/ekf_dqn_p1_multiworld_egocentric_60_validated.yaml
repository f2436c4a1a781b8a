# One change on ekf_dqn_p1_multiworld_egocentric_60.yaml (sixty training rooms, 101-160):
# greedy validation rounds on ten rooms it neither trains nor is tested on (192-201; the
# held-out test rooms are 1-10), after episode 100, every 20 episodes and after the last, 20
# episodes a round (each room twice, from other starts); the run hands on the best round's
# network (validation.py's rule). docs/results/multiworld_validation/.
extends: ekf_dqn_p1_multiworld_egocentric_60.yaml
run:
  name: ekf_dqn_p1_multiworld_egocentric_60_validated
validation:
  every: 20
  start: 100
  episodes: 20
  worlds:
    - generated/room_192
    - generated/room_193
    - generated/room_194
    - generated/room_195
    - generated/room_196
    - generated/room_197
    - generated/room_198
    - generated/room_199
    - generated/room_200
    - generated/room_201
