# A generated world: scripts/generate_worlds.py --seeds 193 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (478 draw(s) of the seed's random stream until one passed).
name: room_193
floor_color: [133, 158, 150]
walls:
- name: wall_south
  center: [2.947, -2.05]
  size: [9.093, 0.1, 1.0]
- name: wall_north
  center: [2.947, 4.308]
  size: [9.093, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.129]
  size: [0.1, 6.458, 1.0]
- name: wall_east
  center: [7.443, 1.129]
  size: [0.1, 6.458, 1.0]
obstacles:
- name: obstacle_0
  center: [-0.418, 3.767]
  size: [1.139, 0.776, 0.502]
  yaw: 0.088
  color: [122, 130, 216]
- name: obstacle_1
  center: [6.098, -1.525]
  size: [1.135, 0.493, 0.708]
  yaw: -1.095
  color: [153, 122, 96]
- name: obstacle_2
  center: [5.314, -1.73]
  size: [0.642, 0.475, 0.499]
  yaw: -1.133
  color: [80, 48, 216]
- name: obstacle_3
  center: [5.628, -0.662]
  size: [0.612, 0.316, 0.475]
  yaw: 1.159
  color: [127, 206, 132]
targets:
- name: green
  center: [2.517, 2.525]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [2.298, -0.68]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [-0.599, 0.523]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.247, y: 2.556, theta: -0.118, random_xy: 0.2, random_theta: 0.15}
