# A generated world: scripts/generate_worlds.py --seeds 167 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 5 boxes, three targets reachable from the start with 0.45 m to spare
# (285 draw(s) of the seed's random stream until one passed).
name: room_167
floor_color: [184, 152, 142]
walls:
- name: wall_south
  center: [2.984, -2.05]
  size: [9.168, 0.1, 1.0]
- name: wall_north
  center: [2.984, 6.418]
  size: [9.168, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.184]
  size: [0.1, 8.568, 1.0]
- name: wall_east
  center: [7.518, 2.184]
  size: [0.1, 8.568, 1.0]
obstacles:
- name: obstacle_0
  center: [-1.489, 5.912]
  size: [1.391, 0.724, 0.827]
  yaw: -1.061
  color: [76, 184, 87]
- name: obstacle_1
  center: [3.443, 4.042]
  size: [0.773, 0.59, 0.678]
  yaw: -1.352
  color: [183, 183, 141]
- name: obstacle_2
  center: [2.694, 6.233]
  size: [1.195, 0.353, 0.577]
  yaw: -0.786
  color: [198, 128, 135]
- name: obstacle_3
  center: [0.823, -0.502]
  size: [0.819, 0.521, 0.944]
  yaw: -0.935
  color: [124, 164, 122]
- name: obstacle_4
  center: [0.906, -0.178]
  size: [0.729, 0.724, 0.723]
  yaw: -0.934
  color: [91, 165, 176]
targets:
- name: green
  center: [3.0, 2.756]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [6.22, 1.277]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [5.925, -1.32]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.357, y: 3.47, theta: 0.18, random_xy: 0.2, random_theta: 0.15}
