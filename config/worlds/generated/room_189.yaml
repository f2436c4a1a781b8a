# A generated world: scripts/generate_worlds.py --seeds 189 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 3 boxes, three targets reachable from the start with 0.45 m to spare
# (275 draw(s) of the seed's random stream until one passed).
name: room_189
floor_color: [182, 183, 131]
walls:
- name: wall_south
  center: [2.62, -2.05]
  size: [8.441, 0.1, 1.0]
- name: wall_north
  center: [2.62, 5.237]
  size: [8.441, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.593]
  size: [0.1, 7.387, 1.0]
- name: wall_east
  center: [6.791, 1.593]
  size: [0.1, 7.387, 1.0]
obstacles:
- name: obstacle_0
  center: [1.945, -1.391]
  size: [0.935, 0.415, 0.433]
  yaw: -0.258
  color: [215, 73, 152]
- name: obstacle_1
  center: [2.301, 0.583]
  size: [1.416, 0.468, 0.515]
  yaw: -0.699
  color: [201, 160, 121]
- name: obstacle_2
  center: [-1.238, 2.186]
  size: [0.786, 0.552, 0.618]
  yaw: -1.555
  color: [116, 102, 127]
targets:
- name: green
  center: [2.812, -0.749]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.681, 1.628]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [5.983, 0.517]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.34, y: 0.123, theta: -0.188, random_xy: 0.2, random_theta: 0.15}
