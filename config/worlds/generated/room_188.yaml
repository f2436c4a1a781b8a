# A generated world: scripts/generate_worlds.py --seeds 188 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 5 boxes, three targets reachable from the start with 0.45 m to spare
# (97 draw(s) of the seed's random stream until one passed).
name: room_188
floor_color: [160, 156, 150]
walls:
- name: wall_south
  center: [3.36, -2.05]
  size: [9.92, 0.1, 1.0]
- name: wall_north
  center: [3.36, 5.558]
  size: [9.92, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.754]
  size: [0.1, 7.708, 1.0]
- name: wall_east
  center: [8.27, 1.754]
  size: [0.1, 7.708, 1.0]
obstacles:
- name: obstacle_0
  center: [3.916, -0.78]
  size: [0.362, 0.796, 0.419]
  yaw: 0.801
  color: [185, 179, 61]
- name: obstacle_1
  center: [5.122, 4.178]
  size: [1.369, 0.461, 0.493]
  yaw: 0.039
  color: [56, 81, 133]
- name: obstacle_2
  center: [8.223, 3.608]
  size: [1.42, 0.667, 0.722]
  yaw: -0.107
  color: [95, 112, 113]
- name: obstacle_3
  center: [0.425, 0.505]
  size: [1.105, 0.573, 0.555]
  yaw: 1.128
  color: [161, 142, 74]
- name: obstacle_4
  center: [3.048, 1.249]
  size: [0.962, 0.661, 0.45]
  yaw: -0.892
  color: [77, 111, 129]
targets:
- name: green
  center: [2.913, 2.613]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.942, 0.551]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [7.433, -0.173]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.353, y: 2.899, theta: -0.144, random_xy: 0.2, random_theta: 0.15}
