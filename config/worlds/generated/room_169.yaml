# A generated world: scripts/generate_worlds.py --seeds 169 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 3 boxes, three targets reachable from the start with 0.45 m to spare
# (12 draw(s) of the seed's random stream until one passed).
name: room_169
floor_color: [146, 167, 151]
walls:
- name: wall_south
  center: [1.459, -2.05]
  size: [6.117, 0.1, 1.0]
- name: wall_north
  center: [1.459, 5.818]
  size: [6.117, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.884]
  size: [0.1, 7.968, 1.0]
- name: wall_east
  center: [4.467, 1.884]
  size: [0.1, 7.968, 1.0]
obstacles:
- name: obstacle_0
  center: [-1.063, 4.272]
  size: [0.864, 0.561, 0.959]
  yaw: -1.418
  color: [59, 161, 68]
- name: obstacle_1
  center: [1.738, -0.354]
  size: [1.099, 0.384, 0.701]
  yaw: 1.457
  color: [104, 133, 49]
- name: obstacle_2
  center: [1.219, -0.414]
  size: [1.478, 0.634, 0.849]
  yaw: 0.816
  color: [94, 146, 82]
targets:
- name: green
  center: [1.552, 5.09]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.053, 3.09]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [2.963, -0.124]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.007, y: 2.062, theta: 0.861, random_xy: 0.2, random_theta: 0.15}
