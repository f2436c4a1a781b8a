# A generated world: scripts/generate_worlds.py --seeds 162 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (44 draw(s) of the seed's random stream until one passed).
name: room_162
floor_color: [180, 143, 176]
walls:
- name: wall_south
  center: [2.92, -2.05]
  size: [9.04, 0.1, 1.0]
- name: wall_north
  center: [2.92, 5.793]
  size: [9.04, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.872]
  size: [0.1, 7.943, 1.0]
- name: wall_east
  center: [7.39, 1.872]
  size: [0.1, 7.943, 1.0]
obstacles:
- name: obstacle_0
  center: [5.48, -1.613]
  size: [0.653, 0.648, 0.607]
  yaw: 1.011
  color: [88, 154, 189]
- name: obstacle_1
  center: [3.319, -1.494]
  size: [0.344, 0.43, 0.655]
  yaw: -1.176
  color: [55, 112, 156]
- name: obstacle_2
  center: [2.447, -0.367]
  size: [0.997, 0.316, 0.694]
  yaw: 0.78
  color: [71, 78, 104]
- name: obstacle_3
  center: [4.325, -1.912]
  size: [0.362, 0.304, 0.654]
  yaw: 1.372
  color: [187, 134, 214]
targets:
- name: green
  center: [0.894, 5.041]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.382, 4.217]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [6.652, 2.13]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.412, y: 2.443, theta: 0.696, random_xy: 0.2, random_theta: 0.15}
