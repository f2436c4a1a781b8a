# A generated world: scripts/generate_worlds.py --seeds 171 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 4 boxes, three targets reachable from the start with 0.45 m to spare
# (1906 draw(s) of the seed's random stream until one passed).
name: room_171
floor_color: [199, 196, 164]
walls:
- name: wall_south
  center: [3.384, -2.05]
  size: [9.967, 0.1, 1.0]
- name: wall_north
  center: [3.384, 6.765]
  size: [9.967, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.357]
  size: [0.1, 8.915, 1.0]
- name: wall_east
  center: [8.317, 2.357]
  size: [0.1, 8.915, 1.0]
obstacles:
- name: obstacle_0
  center: [7.606, 3.976]
  size: [1.564, 0.742, 0.845]
  yaw: 0.788
  color: [119, 144, 169]
- name: obstacle_1
  center: [5.326, 0.502]
  size: [1.504, 0.677, 0.952]
  yaw: -0.184
  color: [109, 147, 158]
- name: obstacle_2
  center: [7.313, 4.187]
  size: [1.301, 0.5, 0.715]
  yaw: 0.91
  color: [135, 138, 210]
- name: obstacle_3
  center: [4.263, -0.685]
  size: [0.705, 0.352, 0.695]
  yaw: -1.416
  color: [114, 198, 161]
targets:
- name: green
  center: [2.54, 0.353]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.897, 2.62]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [6.447, 4.603]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.223, y: -0.457, theta: 0.142, random_xy: 0.2, random_theta: 0.15}
