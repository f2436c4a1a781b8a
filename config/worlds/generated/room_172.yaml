# A generated world: scripts/generate_worlds.py --seeds 172 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (112 draw(s) of the seed's random stream until one passed).
name: room_172
floor_color: [183, 193, 130]
walls:
- name: wall_south
  center: [3.036, -2.05]
  size: [9.272, 0.1, 1.0]
- name: wall_north
  center: [3.036, 5.937]
  size: [9.272, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.943]
  size: [0.1, 8.087, 1.0]
- name: wall_east
  center: [7.622, 1.943]
  size: [0.1, 8.087, 1.0]
obstacles:
- name: obstacle_0
  center: [-1.313, 4.249]
  size: [0.83, 0.378, 0.843]
  yaw: 0.927
  color: [115, 186, 65]
- name: obstacle_1
  center: [4.504, 3.47]
  size: [1.114, 0.447, 0.575]
  yaw: -1.393
  color: [108, 115, 97]
- name: obstacle_2
  center: [7.189, 5.744]
  size: [1.25, 0.649, 0.91]
  yaw: 0.744
  color: [208, 173, 117]
- name: obstacle_3
  center: [3.585, -0.9]
  size: [1.13, 0.696, 0.83]
  yaw: -0.308
  color: [173, 47, 63]
targets:
- name: green
  center: [-0.154, 3.273]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [2.908, 3.397]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [4.863, 1.262]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.035, y: 0.664, theta: 2.087, random_xy: 0.2, random_theta: 0.15}
