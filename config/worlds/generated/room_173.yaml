# A generated world: scripts/generate_worlds.py --seeds 173 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (489 draw(s) of the seed's random stream until one passed).
name: room_173
floor_color: [131, 163, 149]
walls:
- name: wall_south
  center: [2.741, -2.05]
  size: [8.681, 0.1, 1.0]
- name: wall_north
  center: [2.741, 6.057]
  size: [8.681, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.004]
  size: [0.1, 8.207, 1.0]
- name: wall_east
  center: [7.031, 2.004]
  size: [0.1, 8.207, 1.0]
obstacles:
- name: obstacle_0
  center: [4.75, 0.678]
  size: [1.47, 0.345, 0.633]
  yaw: 0.922
  color: [169, 116, 119]
- name: obstacle_1
  center: [3.827, 3.652]
  size: [0.461, 0.569, 0.88]
  yaw: 1.299
  color: [128, 176, 119]
- name: obstacle_2
  center: [-1.367, 2.256]
  size: [0.304, 0.321, 0.456]
  yaw: -0.253
  color: [126, 40, 105]
- name: obstacle_3
  center: [6.899, -1.528]
  size: [0.829, 0.313, 0.917]
  yaw: -1.064
  color: [197, 67, 123]
targets:
- name: green
  center: [2.483, 0.594]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [2.757, 4.261]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [-0.208, 2.612]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.035, y: 0.156, theta: 0.186, random_xy: 0.2, random_theta: 0.15}
