# A generated world: scripts/generate_worlds.py --seeds 196 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (126 draw(s) of the seed's random stream until one passed).
name: room_196
floor_color: [176, 133, 132]
walls:
- name: wall_south
  center: [2.919, -2.05]
  size: [9.038, 0.1, 1.0]
- name: wall_north
  center: [2.919, 6.219]
  size: [9.038, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.084]
  size: [0.1, 8.369, 1.0]
- name: wall_east
  center: [7.388, 2.084]
  size: [0.1, 8.369, 1.0]
obstacles:
- name: obstacle_0
  center: [3.527, 4.899]
  size: [1.317, 0.681, 0.692]
  yaw: -1.161
  color: [208, 61, 136]
- name: obstacle_1
  center: [7.339, 2.846]
  size: [0.798, 0.545, 0.565]
  yaw: -1.144
  color: [196, 104, 131]
- name: obstacle_2
  center: [6.607, 1.34]
  size: [1.075, 0.352, 0.596]
  yaw: -0.259
  color: [80, 208, 154]
- name: obstacle_3
  center: [5.214, 3.484]
  size: [0.378, 0.42, 0.636]
  yaw: 0.423
  color: [188, 70, 182]
targets:
- name: green
  center: [-0.493, 1.265]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [1.27, -1.216]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [2.717, 1.287]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.227, y: 3.943, theta: -2.029, random_xy: 0.2, random_theta: 0.15}
