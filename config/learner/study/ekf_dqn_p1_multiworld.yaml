# Issue 16 part 3 (b): the default recipe (EKF-DQN(1)) trained on twenty generated worlds,
# each training episode in one drawn from (seed, episode); greedy evaluation on ~world_file
# (the track) and, by scripts/cross_world_eval.py, on the held-out rooms 1-10.
extends: ../ekf_dqn_p1.yaml
# These runs hand on their final network, as they did when docs/results/multiworld was made
# (before validation became the default): validation drives ~world_file (the track), which
# says little about held-out rooms.
validation:
  every: 0
# One-step returns, too: 3-step returns (dqn.yaml) came after these runs.
dqn:
  n_step: 1
run:
  name: ekf_dqn_p1_multiworld
  training_worlds:
    - generated/room_101
    - generated/room_102
    - generated/room_103
    - generated/room_104
    - generated/room_105
    - generated/room_106
    - generated/room_107
    - generated/room_108
    - generated/room_109
    - generated/room_110
    - generated/room_111
    - generated/room_112
    - generated/room_113
    - generated/room_114
    - generated/room_115
    - generated/room_116
    - generated/room_117
    - generated/room_118
    - generated/room_119
    - generated/room_120
# Without the sonar in the state (features.sonar: false), the default when its study ran.
features:
  sonar: false
