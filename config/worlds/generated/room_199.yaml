# A generated world: scripts/generate_worlds.py --seeds 199 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 5 boxes, three targets reachable from the start with 0.45 m to spare
# (6 draw(s) of the seed's random stream until one passed).
name: room_199
floor_color: [134, 149, 135]
walls:
- name: wall_south
  center: [2.282, -2.05]
  size: [7.764, 0.1, 1.0]
- name: wall_north
  center: [2.282, 5.135]
  size: [7.764, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.543]
  size: [0.1, 7.285, 1.0]
- name: wall_east
  center: [6.114, 1.543]
  size: [0.1, 7.285, 1.0]
obstacles:
- name: obstacle_0
  center: [6.076, 0.906]
  size: [1.214, 0.469, 0.821]
  yaw: -0.156
  color: [132, 115, 184]
- name: obstacle_1
  center: [3.474, -0.838]
  size: [1.548, 0.602, 0.455]
  yaw: -0.841
  color: [116, 101, 216]
- name: obstacle_2
  center: [2.207, -0.238]
  size: [0.317, 0.724, 0.584]
  yaw: 1.012
  color: [212, 83, 105]
- name: obstacle_3
  center: [5.185, -1.173]
  size: [0.472, 0.665, 0.796]
  yaw: 0.402
  color: [73, 190, 69]
- name: obstacle_4
  center: [4.614, 4.997]
  size: [1.494, 0.596, 0.785]
  yaw: -1.028
  color: [138, 178, 64]
targets:
- name: green
  center: [2.385, 0.832]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.004, 3.28]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [-0.063, 3.799]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.19, y: 3.546, theta: -0.851, random_xy: 0.2, random_theta: 0.15}
