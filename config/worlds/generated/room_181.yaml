# A generated world: scripts/generate_worlds.py --seeds 181 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 3 boxes, three targets reachable from the start with 0.45 m to spare
# (46 draw(s) of the seed's random stream until one passed).
name: room_181
floor_color: [191, 167, 168]
walls:
- name: wall_south
  center: [3.366, -2.05]
  size: [9.932, 0.1, 1.0]
- name: wall_north
  center: [3.366, 6.434]
  size: [9.932, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.192]
  size: [0.1, 8.584, 1.0]
- name: wall_east
  center: [8.282, 2.192]
  size: [0.1, 8.584, 1.0]
obstacles:
- name: obstacle_0
  center: [3.081, 6.406]
  size: [0.663, 0.61, 0.763]
  yaw: 1.289
  color: [74, 180, 215]
- name: obstacle_1
  center: [1.717, 6.307]
  size: [1.019, 0.71, 0.61]
  yaw: -1.224
  color: [58, 188, 155]
- name: obstacle_2
  center: [5.387, 5.969]
  size: [1.256, 0.782, 0.853]
  yaw: -1.275
  color: [102, 198, 185]
targets:
- name: green
  center: [1.524, 1.55]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.315, 3.269]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [1.995, 5.042]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.456, y: -0.389, theta: 0.3, random_xy: 0.2, random_theta: 0.15}
