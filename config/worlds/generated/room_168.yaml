# A generated world: scripts/generate_worlds.py --seeds 168 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 7 boxes, three targets reachable from the start with 0.45 m to spare
# (10 draw(s) of the seed's random stream until one passed).
name: room_168
floor_color: [197, 143, 185]
walls:
- name: wall_south
  center: [2.636, -2.05]
  size: [8.472, 0.1, 1.0]
- name: wall_north
  center: [2.636, 6.506]
  size: [8.472, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.228]
  size: [0.1, 8.656, 1.0]
- name: wall_east
  center: [6.822, 2.228]
  size: [0.1, 8.656, 1.0]
obstacles:
- name: obstacle_0
  center: [6.249, 3.658]
  size: [0.492, 0.668, 0.944]
  yaw: -0.269
  color: [120, 155, 175]
- name: obstacle_1
  center: [1.965, 3.434]
  size: [0.85, 0.414, 0.858]
  yaw: 0.556
  color: [57, 145, 96]
- name: obstacle_2
  center: [4.002, -0.609]
  size: [0.613, 0.498, 0.86]
  yaw: 0.02
  color: [105, 95, 74]
- name: obstacle_3
  center: [5.304, -1.448]
  size: [1.58, 0.693, 0.548]
  yaw: 0.429
  color: [63, 103, 167]
- name: obstacle_4
  center: [6.267, -1.184]
  size: [1.467, 0.404, 0.704]
  yaw: 1.437
  color: [175, 113, 125]
- name: obstacle_5
  center: [-1.03, 4.707]
  size: [1.262, 0.793, 0.772]
  yaw: -0.78
  color: [70, 71, 108]
- name: obstacle_6
  center: [6.525, 5.987]
  size: [0.379, 0.444, 0.431]
  yaw: 1.328
  color: [52, 152, 201]
targets:
- name: green
  center: [1.941, 2.272]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [1.997, -1.178]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [-0.542, -0.991]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.235, y: 1.026, theta: 0.699, random_xy: 0.2, random_theta: 0.15}
