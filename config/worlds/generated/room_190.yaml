# A generated world: scripts/generate_worlds.py --seeds 190 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 5 boxes, three targets reachable from the start with 0.45 m to spare
# (1076 draw(s) of the seed's random stream until one passed).
name: room_190
floor_color: [165, 179, 184]
walls:
- name: wall_south
  center: [1.914, -2.05]
  size: [7.029, 0.1, 1.0]
- name: wall_north
  center: [1.914, 5.81]
  size: [7.029, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.88]
  size: [0.1, 7.96, 1.0]
- name: wall_east
  center: [5.379, 1.88]
  size: [0.1, 7.96, 1.0]
obstacles:
- name: obstacle_0
  center: [0.339, 0.453]
  size: [1.238, 0.612, 0.583]
  yaw: 0.594
  color: [102, 179, 165]
- name: obstacle_1
  center: [3.571, -0.733]
  size: [0.703, 0.613, 0.736]
  yaw: 1.115
  color: [210, 132, 144]
- name: obstacle_2
  center: [3.716, -1.86]
  size: [1.491, 0.766, 0.758]
  yaw: 0.889
  color: [66, 175, 74]
- name: obstacle_3
  center: [4.103, -1.093]
  size: [1.011, 0.568, 0.821]
  yaw: 0.217
  color: [151, 143, 70]
- name: obstacle_4
  center: [-0.67, -0.77]
  size: [0.916, 0.588, 0.62]
  yaw: -0.496
  color: [213, 51, 146]
targets:
- name: green
  center: [2.711, 3.758]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.465, 1.016]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [1.058, -1.046]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.496, y: 2.778, theta: -0.153, random_xy: 0.2, random_theta: 0.15}
