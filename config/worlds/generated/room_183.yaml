# A generated world: scripts/generate_worlds.py --seeds 183 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (136 draw(s) of the seed's random stream until one passed).
name: room_183
floor_color: [140, 138, 152]
walls:
- name: wall_south
  center: [2.97, -2.05]
  size: [9.141, 0.1, 1.0]
- name: wall_north
  center: [2.97, 5.428]
  size: [9.141, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.689]
  size: [0.1, 7.578, 1.0]
- name: wall_east
  center: [7.491, 1.689]
  size: [0.1, 7.578, 1.0]
obstacles:
- name: obstacle_0
  center: [4.679, -2.033]
  size: [0.956, 0.585, 0.776]
  yaw: 0.907
  color: [113, 107, 116]
- name: obstacle_1
  center: [5.124, -1.697]
  size: [0.552, 0.765, 0.941]
  yaw: -0.98
  color: [170, 128, 201]
- name: obstacle_2
  center: [1.672, 5.237]
  size: [1.432, 0.642, 0.73]
  yaw: -1.436
  color: [162, 112, 117]
- name: obstacle_3
  center: [2.98, -1.764]
  size: [1.167, 0.497, 0.939]
  yaw: -1.075
  color: [84, 182, 127]
targets:
- name: green
  center: [3.237, 3.206]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.352, 0.261]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [0.473, 0.477]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.18, y: 2.901, theta: 0.328, random_xy: 0.2, random_theta: 0.15}
