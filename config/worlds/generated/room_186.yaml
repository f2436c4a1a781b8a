# A generated world: scripts/generate_worlds.py --seeds 186 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (1461 draw(s) of the seed's random stream until one passed).
name: room_186
floor_color: [151, 164, 188]
walls:
- name: wall_south
  center: [3.324, -2.05]
  size: [9.848, 0.1, 1.0]
- name: wall_north
  center: [3.324, 3.706]
  size: [9.848, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 0.828]
  size: [0.1, 5.856, 1.0]
- name: wall_east
  center: [8.198, 0.828]
  size: [0.1, 5.856, 1.0]
obstacles:
- name: obstacle_0
  center: [6.257, 1.583]
  size: [0.851, 0.786, 0.801]
  yaw: -0.285
  color: [148, 139, 42]
- name: obstacle_1
  center: [3.078, -0.026]
  size: [1.386, 0.417, 0.705]
  yaw: -1.357
  color: [108, 77, 146]
- name: obstacle_2
  center: [-1.14, -1.918]
  size: [1.452, 0.376, 0.444]
  yaw: 0.557
  color: [138, 127, 218]
- name: obstacle_3
  center: [7.994, -0.019]
  size: [0.776, 0.763, 0.916]
  yaw: 0.692
  color: [119, 57, 112]
targets:
- name: green
  center: [1.202, 2.529]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.628, 2.851]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [5.498, -0.241]
  radius: 0.35
  color: [15, 15, 15]
start: {x: 0.01, y: 0.245, theta: 1.209, random_xy: 0.2, random_theta: 0.15}
