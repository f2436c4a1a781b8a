# A generated world: scripts/generate_worlds.py --seeds 174 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (803 draw(s) of the seed's random stream until one passed).
name: room_174
floor_color: [130, 194, 171]
walls:
- name: wall_south
  center: [2.216, -2.05]
  size: [7.632, 0.1, 1.0]
- name: wall_north
  center: [2.216, 6.306]
  size: [7.632, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.128]
  size: [0.1, 8.456, 1.0]
- name: wall_east
  center: [5.982, 2.128]
  size: [0.1, 8.456, 1.0]
obstacles:
- name: obstacle_0
  center: [-1.104, 5.839]
  size: [0.359, 0.455, 0.879]
  yaw: -1.55
  color: [171, 198, 152]
- name: obstacle_1
  center: [5.708, -2.037]
  size: [0.803, 0.72, 0.69]
  yaw: -0.909
  color: [175, 41, 105]
- name: obstacle_2
  center: [-0.763, 3.535]
  size: [0.366, 0.572, 0.9]
  yaw: -0.104
  color: [82, 133, 184]
- name: obstacle_3
  center: [5.904, 3.53]
  size: [1.17, 0.588, 0.571]
  yaw: -0.217
  color: [200, 80, 70]
targets:
- name: green
  center: [1.696, 4.107]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.829, 2.083]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [4.062, -0.315]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.289, y: 2.047, theta: 1.063, random_xy: 0.2, random_theta: 0.15}
