# A generated world: scripts/generate_worlds.py --seeds 179 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (437 draw(s) of the seed's random stream until one passed).
name: room_179
floor_color: [198, 153, 149]
walls:
- name: wall_south
  center: [3.368, -2.05]
  size: [9.936, 0.1, 1.0]
- name: wall_north
  center: [3.368, 6.167]
  size: [9.936, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.059]
  size: [0.1, 8.317, 1.0]
- name: wall_east
  center: [8.286, 2.059]
  size: [0.1, 8.317, 1.0]
obstacles:
- name: obstacle_0
  center: [6.92, 5.118]
  size: [1.499, 0.481, 0.626]
  yaw: 1.414
  color: [198, 47, 115]
- name: obstacle_1
  center: [1.456, 2.571]
  size: [0.33, 0.305, 0.759]
  yaw: 0.519
  color: [153, 139, 62]
- name: obstacle_2
  center: [7.284, -0.606]
  size: [1.57, 0.527, 0.97]
  yaw: -0.118
  color: [79, 167, 106]
- name: obstacle_3
  center: [4.548, 3.674]
  size: [1.004, 0.398, 0.572]
  yaw: 0.618
  color: [56, 93, 154]
targets:
- name: green
  center: [2.585, -0.902]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [5.171, -1.019]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [7.137, 2.214]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.274, y: 1.218, theta: -0.472, random_xy: 0.2, random_theta: 0.15}
