# A generated world: scripts/generate_worlds.py --seeds 165 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 6 boxes, three targets reachable from the start with 0.45 m to spare
# (580 draw(s) of the seed's random stream until one passed).
name: room_165
floor_color: [172, 172, 140]
walls:
- name: wall_south
  center: [3.146, -2.05]
  size: [9.493, 0.1, 1.0]
- name: wall_north
  center: [3.146, 6.855]
  size: [9.493, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.403]
  size: [0.1, 9.005, 1.0]
- name: wall_east
  center: [7.843, 2.403]
  size: [0.1, 9.005, 1.0]
obstacles:
- name: obstacle_0
  center: [6.831, -0.358]
  size: [0.399, 0.369, 0.479]
  yaw: 0.503
  color: [198, 144, 93]
- name: obstacle_1
  center: [1.17, 2.808]
  size: [0.502, 0.773, 0.522]
  yaw: -0.449
  color: [152, 153, 46]
- name: obstacle_2
  center: [5.774, -0.54]
  size: [0.863, 0.303, 0.958]
  yaw: -1.493
  color: [153, 158, 86]
- name: obstacle_3
  center: [1.13, -0.341]
  size: [0.503, 0.793, 0.496]
  yaw: -0.601
  color: [58, 111, 171]
- name: obstacle_4
  center: [7.123, 4.754]
  size: [1.01, 0.616, 0.435]
  yaw: 1.086
  color: [129, 200, 194]
- name: obstacle_5
  center: [6.778, 3.192]
  size: [0.515, 0.713, 0.473]
  yaw: -1.407
  color: [72, 71, 110]
targets:
- name: green
  center: [1.55, 0.651]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.649, 1.899]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [3.238, 4.316]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.257, y: 2.983, theta: -0.689, random_xy: 0.2, random_theta: 0.15}
