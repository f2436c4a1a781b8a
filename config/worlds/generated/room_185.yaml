# A generated world: scripts/generate_worlds.py --seeds 185 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 6 boxes, three targets reachable from the start with 0.45 m to spare
# (155 draw(s) of the seed's random stream until one passed).
name: room_185
floor_color: [133, 197, 181]
walls:
- name: wall_south
  center: [2.013, -2.05]
  size: [7.226, 0.1, 1.0]
- name: wall_north
  center: [2.013, 5.665]
  size: [7.226, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.807]
  size: [0.1, 7.815, 1.0]
- name: wall_east
  center: [5.576, 1.807]
  size: [0.1, 7.815, 1.0]
obstacles:
- name: obstacle_0
  center: [4.009, 0.374]
  size: [0.446, 0.468, 0.835]
  yaw: 1.538
  color: [166, 93, 141]
- name: obstacle_1
  center: [0.237, -1.617]
  size: [1.241, 0.662, 0.763]
  yaw: -1.372
  color: [73, 63, 83]
- name: obstacle_2
  center: [-1.284, -0.439]
  size: [1.121, 0.737, 0.523]
  yaw: -0.372
  color: [162, 71, 186]
- name: obstacle_3
  center: [-1.536, 0.899]
  size: [1.275, 0.606, 0.986]
  yaw: -0.589
  color: [117, 131, 135]
- name: obstacle_4
  center: [-0.263, 0.311]
  size: [1.018, 0.525, 0.499]
  yaw: -0.715
  color: [44, 158, 198]
- name: obstacle_5
  center: [3.64, 5.638]
  size: [1.1, 0.474, 0.583]
  yaw: 0.493
  color: [45, 199, 63]
targets:
- name: green
  center: [3.053, 4.455]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.283, 1.207]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [1.036, 0.038]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.227, y: 2.8, theta: 0.47, random_xy: 0.2, random_theta: 0.15}
