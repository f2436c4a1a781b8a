# A generated world: scripts/generate_worlds.py --seeds 198 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (118 draw(s) of the seed's random stream until one passed).
name: room_198
floor_color: [190, 134, 189]
walls:
- name: wall_south
  center: [2.891, -2.05]
  size: [8.982, 0.1, 1.0]
- name: wall_north
  center: [2.891, 5.969]
  size: [8.982, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.96]
  size: [0.1, 8.119, 1.0]
- name: wall_east
  center: [7.332, 1.96]
  size: [0.1, 8.119, 1.0]
obstacles:
- name: obstacle_0
  center: [5.728, 0.103]
  size: [0.812, 0.685, 0.401]
  yaw: -0.989
  color: [64, 97, 168]
- name: obstacle_1
  center: [1.019, 1.074]
  size: [0.486, 0.312, 0.77]
  yaw: 0.352
  color: [187, 47, 148]
- name: obstacle_2
  center: [5.071, 2.747]
  size: [1.39, 0.545, 0.98]
  yaw: 1.569
  color: [77, 42, 213]
- name: obstacle_3
  center: [1.632, 2.981]
  size: [0.745, 0.575, 0.883]
  yaw: 0.134
  color: [122, 162, 67]
targets:
- name: green
  center: [3.215, 5.165]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.334, 2.105]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [2.947, -0.828]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.296, y: 3.976, theta: 0.789, random_xy: 0.2, random_theta: 0.15}
