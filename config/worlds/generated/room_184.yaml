# A generated world: scripts/generate_worlds.py --seeds 184 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 3 boxes, three targets reachable from the start with 0.45 m to spare
# (363 draw(s) of the seed's random stream until one passed).
name: room_184
floor_color: [139, 175, 198]
walls:
- name: wall_south
  center: [3.021, -2.05]
  size: [9.242, 0.1, 1.0]
- name: wall_north
  center: [3.021, 6.791]
  size: [9.242, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.371]
  size: [0.1, 8.941, 1.0]
- name: wall_east
  center: [7.592, 2.371]
  size: [0.1, 8.941, 1.0]
obstacles:
- name: obstacle_0
  center: [7.529, 3.555]
  size: [1.171, 0.562, 0.538]
  yaw: -0.041
  color: [43, 152, 105]
- name: obstacle_1
  center: [3.373, -0.413]
  size: [0.914, 0.335, 0.708]
  yaw: 0.269
  color: [206, 50, 208]
- name: obstacle_2
  center: [3.852, 6.062]
  size: [1.542, 0.349, 0.752]
  yaw: -0.792
  color: [62, 181, 190]
targets:
- name: green
  center: [2.853, 3.823]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [6.062, 2.433]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [4.635, -0.334]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.251, y: 4.267, theta: -0.244, random_xy: 0.2, random_theta: 0.15}
