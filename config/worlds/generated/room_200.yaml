# A generated world: scripts/generate_worlds.py --seeds 200 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 5 boxes, three targets reachable from the start with 0.45 m to spare
# (223 draw(s) of the seed's random stream until one passed).
name: room_200
floor_color: [153, 158, 187]
walls:
- name: wall_south
  center: [2.73, -2.05]
  size: [8.66, 0.1, 1.0]
- name: wall_north
  center: [2.73, 6.869]
  size: [8.66, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.41]
  size: [0.1, 9.019, 1.0]
- name: wall_east
  center: [7.01, 2.41]
  size: [0.1, 9.019, 1.0]
obstacles:
- name: obstacle_0
  center: [3.673, 0.905]
  size: [0.446, 0.521, 0.623]
  yaw: -1.254
  color: [218, 160, 169]
- name: obstacle_1
  center: [6.819, 6.465]
  size: [0.705, 0.457, 0.883]
  yaw: -0.295
  color: [105, 204, 153]
- name: obstacle_2
  center: [0.008, 3.278]
  size: [1.217, 0.684, 0.625]
  yaw: -0.632
  color: [153, 179, 173]
- name: obstacle_3
  center: [-1.27, -1.959]
  size: [1.2, 0.691, 0.73]
  yaw: -1.128
  color: [129, 114, 61]
- name: obstacle_4
  center: [5.341, -0.528]
  size: [1.342, 0.749, 0.459]
  yaw: -1.436
  color: [152, 167, 208]
targets:
- name: green
  center: [2.159, 1.207]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.881, 3.19]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [3.706, 5.801]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.329, y: -0.33, theta: 0.317, random_xy: 0.2, random_theta: 0.15}
