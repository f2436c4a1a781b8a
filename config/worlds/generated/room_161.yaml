# A generated world: scripts/generate_worlds.py --seeds 161 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 6 boxes, three targets reachable from the start with 0.45 m to spare
# (239 draw(s) of the seed's random stream until one passed).
name: room_161
floor_color: [143, 173, 192]
walls:
- name: wall_south
  center: [3.209, -2.05]
  size: [9.618, 0.1, 1.0]
- name: wall_north
  center: [3.209, 5.053]
  size: [9.618, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.501]
  size: [0.1, 7.203, 1.0]
- name: wall_east
  center: [7.968, 1.501]
  size: [0.1, 7.203, 1.0]
obstacles:
- name: obstacle_0
  center: [0.44, 4.854]
  size: [1.104, 0.736, 0.785]
  yaw: -0.282
  color: [45, 162, 63]
- name: obstacle_1
  center: [6.387, 0.813]
  size: [1.053, 0.339, 0.885]
  yaw: 0.669
  color: [139, 54, 187]
- name: obstacle_2
  center: [3.817, 3.304]
  size: [0.454, 0.789, 0.552]
  yaw: -1.362
  color: [78, 67, 90]
- name: obstacle_3
  center: [3.469, 3.307]
  size: [0.982, 0.633, 0.486]
  yaw: -0.185
  color: [215, 102, 187]
- name: obstacle_4
  center: [7.74, 1.412]
  size: [0.539, 0.8, 0.747]
  yaw: 1.308
  color: [76, 109, 164]
- name: obstacle_5
  center: [1.194, 1.446]
  size: [1.129, 0.382, 0.592]
  yaw: -1.33
  color: [100, 59, 124]
targets:
- name: green
  center: [1.981, 2.721]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.709, 1.712]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [2.41, 0.408]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.511, y: 2.247, theta: -0.216, random_xy: 0.2, random_theta: 0.15}
