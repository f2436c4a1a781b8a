# A generated world: scripts/generate_worlds.py --seeds 194 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 6 boxes, three targets reachable from the start with 0.45 m to spare
# (711 draw(s) of the seed's random stream until one passed).
name: room_194
floor_color: [136, 139, 151]
walls:
- name: wall_south
  center: [2.998, -2.05]
  size: [9.197, 0.1, 1.0]
- name: wall_north
  center: [2.998, 5.627]
  size: [9.197, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.789]
  size: [0.1, 7.777, 1.0]
- name: wall_east
  center: [7.547, 1.789]
  size: [0.1, 7.777, 1.0]
obstacles:
- name: obstacle_0
  center: [1.21, 3.672]
  size: [0.844, 0.772, 0.691]
  yaw: 1.055
  color: [54, 178, 142]
- name: obstacle_1
  center: [5.121, 5.209]
  size: [1.138, 0.779, 0.715]
  yaw: 1.044
  color: [214, 151, 174]
- name: obstacle_2
  center: [-1.372, -0.656]
  size: [1.572, 0.524, 0.618]
  yaw: 1.351
  color: [217, 97, 63]
- name: obstacle_3
  center: [7.057, 4.176]
  size: [0.633, 0.637, 0.916]
  yaw: 0.916
  color: [55, 84, 177]
- name: obstacle_4
  center: [-0.988, -2.002]
  size: [0.498, 0.624, 0.858]
  yaw: 0.587
  color: [186, 69, 73]
- name: obstacle_5
  center: [6.235, 0.495]
  size: [0.541, 0.33, 0.833]
  yaw: -0.195
  color: [81, 136, 216]
targets:
- name: green
  center: [1.232, 1.926]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.666, 3.454]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [5.294, 1.104]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.033, y: -0.444, theta: 1.106, random_xy: 0.2, random_theta: 0.15}
