# A generated world: scripts/generate_worlds.py --seeds 177 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (814 draw(s) of the seed's random stream until one passed).
name: room_177
floor_color: [152, 184, 157]
walls:
- name: wall_south
  center: [3.268, -2.05]
  size: [9.736, 0.1, 1.0]
- name: wall_north
  center: [3.268, 6.188]
  size: [9.736, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.069]
  size: [0.1, 8.338, 1.0]
- name: wall_east
  center: [8.086, 2.069]
  size: [0.1, 8.338, 1.0]
obstacles:
- name: obstacle_0
  center: [4.885, -1.987]
  size: [1.054, 0.725, 0.792]
  yaw: -0.879
  color: [182, 120, 58]
- name: obstacle_1
  center: [7.794, 0.202]
  size: [0.987, 0.527, 0.719]
  yaw: -0.507
  color: [211, 83, 164]
- name: obstacle_2
  center: [-0.873, -0.175]
  size: [0.864, 0.41, 0.428]
  yaw: -0.278
  color: [135, 190, 65]
- name: obstacle_3
  center: [2.999, -0.935]
  size: [1.42, 0.394, 0.788]
  yaw: -0.181
  color: [53, 78, 112]
targets:
- name: green
  center: [2.282, 4.521]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [5.142, 3.754]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [2.875, 2.265]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.294, y: 4.069, theta: -0.274, random_xy: 0.2, random_theta: 0.15}
