# A generated world: scripts/generate_worlds.py --seeds 201 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 5 boxes, three targets reachable from the start with 0.45 m to spare
# (484 draw(s) of the seed's random stream until one passed).
name: room_201
floor_color: [145, 174, 179]
walls:
- name: wall_south
  center: [2.89, -2.05]
  size: [8.98, 0.1, 1.0]
- name: wall_north
  center: [2.89, 5.535]
  size: [8.98, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.743]
  size: [0.1, 7.685, 1.0]
- name: wall_east
  center: [7.33, 1.743]
  size: [0.1, 7.685, 1.0]
obstacles:
- name: obstacle_0
  center: [5.509, -1.138]
  size: [0.902, 0.462, 0.895]
  yaw: 0.063
  color: [157, 56, 66]
- name: obstacle_1
  center: [5.233, 4.323]
  size: [0.402, 0.444, 0.713]
  yaw: -0.978
  color: [101, 202, 183]
- name: obstacle_2
  center: [3.057, 3.644]
  size: [1.451, 0.621, 0.619]
  yaw: -0.848
  color: [149, 40, 153]
- name: obstacle_3
  center: [1.326, -2.018]
  size: [1.14, 0.726, 0.622]
  yaw: -0.858
  color: [46, 138, 157]
- name: obstacle_4
  center: [3.149, 4.161]
  size: [1.481, 0.505, 0.785]
  yaw: 0.649
  color: [88, 65, 194]
targets:
- name: green
  center: [-0.162, -0.273]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [2.83, 0.994]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [6.213, 2.316]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.312, y: 3.371, theta: -1.659, random_xy: 0.2, random_theta: 0.15}
