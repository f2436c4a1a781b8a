# A generated world: scripts/generate_worlds.py --seeds 176 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 7 boxes, three targets reachable from the start with 0.45 m to spare
# (1241 draw(s) of the seed's random stream until one passed).
name: room_176
floor_color: [144, 180, 177]
walls:
- name: wall_south
  center: [3.402, -2.05]
  size: [10.005, 0.1, 1.0]
- name: wall_north
  center: [3.402, 6.673]
  size: [10.005, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.311]
  size: [0.1, 8.823, 1.0]
- name: wall_east
  center: [8.355, 2.311]
  size: [0.1, 8.823, 1.0]
obstacles:
- name: obstacle_0
  center: [4.704, 0.678]
  size: [0.456, 0.678, 0.815]
  yaw: 0.481
  color: [89, 44, 41]
- name: obstacle_1
  center: [-0.176, -1.767]
  size: [1.299, 0.787, 0.741]
  yaw: -0.556
  color: [49, 172, 100]
- name: obstacle_2
  center: [6.127, 6.578]
  size: [0.308, 0.386, 0.546]
  yaw: -1.125
  color: [90, 192, 184]
- name: obstacle_3
  center: [6.69, -1.436]
  size: [1.017, 0.72, 0.469]
  yaw: 0.045
  color: [42, 207, 185]
- name: obstacle_4
  center: [-0.86, 5.458]
  size: [0.396, 0.683, 0.787]
  yaw: -0.168
  color: [206, 74, 152]
- name: obstacle_5
  center: [-0.933, 4.555]
  size: [0.363, 0.786, 0.566]
  yaw: 0.62
  color: [104, 116, 135]
- name: obstacle_6
  center: [1.741, 6.169]
  size: [0.716, 0.403, 0.838]
  yaw: -0.84
  color: [167, 63, 127]
targets:
- name: green
  center: [1.641, 3.022]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.291, 2.06]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [5.198, 4.534]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.194, y: 0.671, theta: 0.624, random_xy: 0.2, random_theta: 0.15}
