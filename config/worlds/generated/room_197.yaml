# A generated world: scripts/generate_worlds.py --seeds 197 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 5 boxes, three targets reachable from the start with 0.45 m to spare
# (212 draw(s) of the seed's random stream until one passed).
name: room_197
floor_color: [137, 174, 181]
walls:
- name: wall_south
  center: [2.865, -2.05]
  size: [8.929, 0.1, 1.0]
- name: wall_north
  center: [2.865, 6.858]
  size: [8.929, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 2.404]
  size: [0.1, 9.008, 1.0]
- name: wall_east
  center: [7.279, 2.404]
  size: [0.1, 9.008, 1.0]
obstacles:
- name: obstacle_0
  center: [6.788, 6.343]
  size: [1.047, 0.791, 0.992]
  yaw: -0.028
  color: [177, 180, 151]
- name: obstacle_1
  center: [0.187, 1.404]
  size: [1.291, 0.605, 0.501]
  yaw: -0.07
  color: [49, 110, 149]
- name: obstacle_2
  center: [4.578, -1.4]
  size: [0.465, 0.773, 0.54]
  yaw: -1.153
  color: [101, 110, 137]
- name: obstacle_3
  center: [-0.712, -1.769]
  size: [1.504, 0.31, 0.7]
  yaw: 0.127
  color: [64, 196, 110]
- name: obstacle_4
  center: [0.494, 5.735]
  size: [0.454, 0.445, 0.726]
  yaw: -1.557
  color: [83, 155, 64]
targets:
- name: green
  center: [2.186, 4.3]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.457, 1.329]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [1.428, 0.191]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.514, y: 4.08, theta: -0.1, random_xy: 0.2, random_theta: 0.15}
