# A generated world: scripts/generate_worlds.py --seeds 187 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 3 boxes, three targets reachable from the start with 0.45 m to spare
# (449 draw(s) of the seed's random stream until one passed).
name: room_187
floor_color: [157, 171, 175]
walls:
- name: wall_south
  center: [2.732, -2.05]
  size: [8.664, 0.1, 1.0]
- name: wall_north
  center: [2.732, 6.655]
  size: [8.664, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.303]
  size: [0.1, 8.805, 1.0]
- name: wall_east
  center: [7.014, 2.303]
  size: [0.1, 8.805, 1.0]
obstacles:
- name: obstacle_0
  center: [6.921, 1.299]
  size: [0.615, 0.32, 0.835]
  yaw: 0.252
  color: [198, 115, 211]
- name: obstacle_1
  center: [6.365, 4.373]
  size: [1.134, 0.4, 0.945]
  yaw: -1.225
  color: [218, 145, 84]
- name: obstacle_2
  center: [-1.059, 0.221]
  size: [1.118, 0.371, 0.841]
  yaw: 0.744
  color: [93, 183, 100]
targets:
- name: green
  center: [1.309, 4.911]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [1.169, 2.079]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [-0.329, -0.231]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.454, y: 2.177, theta: 0.976, random_xy: 0.2, random_theta: 0.15}
