# A generated world: scripts/generate_worlds.py --seeds 192 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 3 boxes, three targets reachable from the start with 0.45 m to spare
# (320 draw(s) of the seed's random stream until one passed).
name: room_192
floor_color: [179, 181, 155]
walls:
- name: wall_south
  center: [3.061, -2.05]
  size: [9.322, 0.1, 1.0]
- name: wall_north
  center: [3.061, 6.647]
  size: [9.322, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.298]
  size: [0.1, 8.797, 1.0]
- name: wall_east
  center: [7.672, 2.298]
  size: [0.1, 8.797, 1.0]
obstacles:
- name: obstacle_0
  center: [4.544, -0.359]
  size: [1.235, 0.671, 0.781]
  yaw: -0.531
  color: [113, 132, 47]
- name: obstacle_1
  center: [5.79, -0.678]
  size: [0.769, 0.386, 0.637]
  yaw: -0.018
  color: [187, 102, 107]
- name: obstacle_2
  center: [1.175, 0.745]
  size: [0.454, 0.729, 0.556]
  yaw: -0.228
  color: [212, 202, 110]
targets:
- name: green
  center: [0.885, 4.815]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.467, 5.127]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [4.653, 2.594]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.454, y: 1.999, theta: 0.963, random_xy: 0.2, random_theta: 0.15}
