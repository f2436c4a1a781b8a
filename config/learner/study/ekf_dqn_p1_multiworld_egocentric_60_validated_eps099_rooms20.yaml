# One change on ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_val40.yaml: the 40
# validation episodes a round drive twenty rooms (182-201, each twice) instead of ten
# (192-201, each four times). Four starts per room did not make the pick better than two
# (docs/results/multiworld_validation40/): the round that scored 39 of 40 on rooms 192-201
# for seed 100 reached 71.5 % on the held-out rooms, the one at 19 of 20 85.5 %. A policy's
# success swings from 0 to 100 % between rooms, so which rooms a round drives may matter more
# than how often. Rooms 182-201 are neither training (101-160) nor test rooms (1-10).
# Against the 20-episode recipe (..._eps099.yaml) this is twice the rooms at the same two
# starts per room. docs/results/multiworld_validation_rooms20/.
extends: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_val40.yaml
run:
  name: ekf_dqn_p1_multiworld_egocentric_60_validated_eps099_rooms20
validation:
  worlds:
    - generated/room_182
    - generated/room_183
    - generated/room_184
    - generated/room_185
    - generated/room_186
    - generated/room_187
    - generated/room_188
    - generated/room_189
    - generated/room_190
    - generated/room_191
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
