# A generated world: scripts/generate_worlds.py --seeds 195 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 5 boxes, three targets reachable from the start with 0.45 m to spare
# (45 draw(s) of the seed's random stream until one passed).
name: room_195
floor_color: [190, 168, 188]
walls:
- name: wall_south
  center: [3.311, -2.05]
  size: [9.822, 0.1, 1.0]
- name: wall_north
  center: [3.311, 6.758]
  size: [9.822, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.354]
  size: [0.1, 8.908, 1.0]
- name: wall_east
  center: [8.172, 2.354]
  size: [0.1, 8.908, 1.0]
obstacles:
- name: obstacle_0
  center: [3.843, 5.156]
  size: [0.58, 0.62, 0.999]
  yaw: 0.56
  color: [149, 185, 177]
- name: obstacle_1
  center: [0.096, -0.419]
  size: [1.32, 0.421, 0.584]
  yaw: 0.263
  color: [110, 204, 200]
- name: obstacle_2
  center: [-1.271, -1.971]
  size: [0.904, 0.313, 0.939]
  yaw: -0.022
  color: [115, 190, 109]
- name: obstacle_3
  center: [-0.123, 5.349]
  size: [1.232, 0.577, 0.651]
  yaw: -0.267
  color: [51, 110, 195]
- name: obstacle_4
  center: [8.011, -0.631]
  size: [0.97, 0.665, 0.552]
  yaw: -1.5
  color: [116, 56, 50]
targets:
- name: green
  center: [2.447, 0.418]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [1.71, 2.929]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [2.63, 5.973]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.332, y: 1.126, theta: -0.5, random_xy: 0.2, random_theta: 0.15}
