# A generated world: scripts/generate_worlds.py --seeds 182 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 3 boxes, three targets reachable from the start with 0.45 m to spare
# (47 draw(s) of the seed's random stream until one passed).
name: room_182
floor_color: [157, 173, 194]
walls:
- name: wall_south
  center: [2.955, -2.05]
  size: [9.11, 0.1, 1.0]
- name: wall_north
  center: [2.955, 5.147]
  size: [9.11, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.549]
  size: [0.1, 7.297, 1.0]
- name: wall_east
  center: [7.46, 1.549]
  size: [0.1, 7.297, 1.0]
obstacles:
- name: obstacle_0
  center: [4.583, 5.119]
  size: [0.348, 0.632, 0.741]
  yaw: 0.443
  color: [77, 66, 208]
- name: obstacle_1
  center: [6.155, -1.921]
  size: [0.772, 0.335, 0.698]
  yaw: 1.473
  color: [44, 54, 160]
- name: obstacle_2
  center: [4.238, 3.796]
  size: [0.436, 0.766, 0.891]
  yaw: -1.14
  color: [117, 103, 121]
targets:
- name: green
  center: [0.832, 2.482]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.152, 1.441]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [6.566, 0.056]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.138, y: -0.4, theta: 0.848, random_xy: 0.2, random_theta: 0.15}
