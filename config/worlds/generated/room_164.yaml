# A generated world: scripts/generate_worlds.py --seeds 164 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 3 boxes, three targets reachable from the start with 0.45 m to spare
# (287 draw(s) of the seed's random stream until one passed).
name: room_164
floor_color: [131, 178, 157]
walls:
- name: wall_south
  center: [2.22, -2.05]
  size: [7.64, 0.1, 1.0]
- name: wall_north
  center: [2.22, 6.63]
  size: [7.64, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.29]
  size: [0.1, 8.78, 1.0]
- name: wall_east
  center: [5.99, 2.29]
  size: [0.1, 8.78, 1.0]
obstacles:
- name: obstacle_0
  center: [5.56, 0.995]
  size: [1.063, 0.741, 0.573]
  yaw: -0.158
  color: [54, 218, 116]
- name: obstacle_1
  center: [-1.282, 4.037]
  size: [0.61, 0.403, 0.47]
  yaw: -0.769
  color: [203, 68, 184]
- name: obstacle_2
  center: [-0.426, -0.839]
  size: [1.321, 0.42, 0.546]
  yaw: -0.813
  color: [201, 138, 48]
targets:
- name: green
  center: [2.836, 1.65]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.073, 4.599]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [-0.052, 3.944]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.276, y: 2.21, theta: -0.063, random_xy: 0.2, random_theta: 0.15}
