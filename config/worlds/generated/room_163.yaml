# A generated world: scripts/generate_worlds.py --seeds 163 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 5 boxes, three targets reachable from the start with 0.45 m to spare
# (785 draw(s) of the seed's random stream until one passed).
name: room_163
floor_color: [167, 160, 150]
walls:
- name: wall_south
  center: [3.425, -2.05]
  size: [10.049, 0.1, 1.0]
- name: wall_north
  center: [3.425, 6.465]
  size: [10.049, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.207]
  size: [0.1, 8.615, 1.0]
- name: wall_east
  center: [8.399, 2.207]
  size: [0.1, 8.615, 1.0]
obstacles:
- name: obstacle_0
  center: [2.36, 5.218]
  size: [0.991, 0.38, 0.835]
  yaw: -0.456
  color: [148, 71, 140]
- name: obstacle_1
  center: [5.866, 3.484]
  size: [1.051, 0.696, 0.956]
  yaw: -0.777
  color: [153, 166, 82]
- name: obstacle_2
  center: [-1.487, 3.252]
  size: [0.676, 0.596, 0.771]
  yaw: 0.335
  color: [51, 79, 95]
- name: obstacle_3
  center: [1.067, 2.269]
  size: [0.901, 0.355, 0.662]
  yaw: 0.67
  color: [56, 179, 52]
- name: obstacle_4
  center: [6.965, 5.789]
  size: [0.711, 0.384, 0.928]
  yaw: 0.376
  color: [191, 43, 120]
targets:
- name: green
  center: [2.856, 2.507]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [5.679, 1.345]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [3.289, 0.374]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.366, y: 4.018, theta: -0.733, random_xy: 0.2, random_theta: 0.15}
