# A generated world: scripts/generate_worlds.py --seeds 180 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 7 boxes, three targets reachable from the start with 0.45 m to spare
# (381 draw(s) of the seed's random stream until one passed).
name: room_180
floor_color: [195, 157, 194]
walls:
- name: wall_south
  center: [3.235, -2.05]
  size: [9.669, 0.1, 1.0]
- name: wall_north
  center: [3.235, 4.773]
  size: [9.669, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.361]
  size: [0.1, 6.923, 1.0]
- name: wall_east
  center: [8.019, 1.361]
  size: [0.1, 6.923, 1.0]
obstacles:
- name: obstacle_0
  center: [3.593, -1.009]
  size: [0.857, 0.65, 0.75]
  yaw: 1.413
  color: [185, 94, 131]
- name: obstacle_1
  center: [7.694, -0.031]
  size: [1.088, 0.397, 0.562]
  yaw: -0.216
  color: [155, 80, 88]
- name: obstacle_2
  center: [3.189, 3.6]
  size: [1.414, 0.558, 0.73]
  yaw: 1.386
  color: [78, 85, 113]
- name: obstacle_3
  center: [6.095, -1.673]
  size: [0.943, 0.486, 0.437]
  yaw: 0.341
  color: [162, 162, 144]
- name: obstacle_4
  center: [3.475, -1.788]
  size: [1.293, 0.324, 0.743]
  yaw: -0.791
  color: [70, 212, 145]
- name: obstacle_5
  center: [0.403, 2.909]
  size: [0.809, 0.423, 0.739]
  yaw: -0.513
  color: [82, 64, 97]
- name: obstacle_6
  center: [2.414, -0.714]
  size: [1.526, 0.677, 0.673]
  yaw: -1.288
  color: [91, 160, 62]
targets:
- name: green
  center: [2.71, 1.081]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.457, 3.081]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [7.186, 1.565]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.426, y: 1.108, theta: 0.243, random_xy: 0.2, random_theta: 0.15}
