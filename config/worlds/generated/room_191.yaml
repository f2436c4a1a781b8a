# A generated world: scripts/generate_worlds.py --seeds 191 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 3 boxes, three targets reachable from the start with 0.45 m to spare
# (148 draw(s) of the seed's random stream until one passed).
name: room_191
floor_color: [182, 130, 185]
walls:
- name: wall_south
  center: [3.14, -2.05]
  size: [9.48, 0.1, 1.0]
- name: wall_north
  center: [3.14, 4.461]
  size: [9.48, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.205]
  size: [0.1, 6.611, 1.0]
- name: wall_east
  center: [7.83, 1.205]
  size: [0.1, 6.611, 1.0]
obstacles:
- name: obstacle_0
  center: [4.997, 2.026]
  size: [0.746, 0.604, 0.892]
  yaw: -1.081
  color: [141, 143, 103]
- name: obstacle_1
  center: [7.468, -0.833]
  size: [1.098, 0.468, 0.413]
  yaw: 0.623
  color: [192, 46, 53]
- name: obstacle_2
  center: [4.938, 3.96]
  size: [0.911, 0.753, 0.48]
  yaw: -0.131
  color: [73, 111, 173]
targets:
- name: green
  center: [1.759, 1.958]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.11, 0.253]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [6.933, 1.88]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.287, y: 0.437, theta: 0.861, random_xy: 0.2, random_theta: 0.15}
