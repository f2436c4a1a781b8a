# A generated world: scripts/generate_worlds.py --seeds 175 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 5 boxes, three targets reachable from the start with 0.45 m to spare
# (140 draw(s) of the seed's random stream until one passed).
name: room_175
floor_color: [151, 192, 153]
walls:
- name: wall_south
  center: [3.294, -2.05]
  size: [9.788, 0.1, 1.0]
- name: wall_north
  center: [3.294, 5.955]
  size: [9.788, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.953]
  size: [0.1, 8.105, 1.0]
- name: wall_east
  center: [8.138, 1.953]
  size: [0.1, 8.105, 1.0]
obstacles:
- name: obstacle_0
  center: [6.066, 4.018]
  size: [0.499, 0.764, 0.822]
  yaw: -0.086
  color: [42, 147, 218]
- name: obstacle_1
  center: [0.182, 3.008]
  size: [1.172, 0.399, 0.661]
  yaw: -0.306
  color: [124, 204, 48]
- name: obstacle_2
  center: [-1.001, -1.508]
  size: [1.564, 0.375, 0.843]
  yaw: 0.732
  color: [58, 71, 125]
- name: obstacle_3
  center: [5.582, -0.13]
  size: [1.36, 0.324, 0.952]
  yaw: -0.524
  color: [69, 188, 106]
- name: obstacle_4
  center: [4.604, 2.8]
  size: [0.315, 0.741, 0.48]
  yaw: 1.205
  color: [59, 80, 73]
targets:
- name: green
  center: [2.233, 2.933]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.264, 0.831]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [1.209, -1.289]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.435, y: 1.314, theta: 0.194, random_xy: 0.2, random_theta: 0.15}
