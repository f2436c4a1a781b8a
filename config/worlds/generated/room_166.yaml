# A generated world: scripts/generate_worlds.py --seeds 166 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 6 boxes, three targets reachable from the start with 0.45 m to spare
# (504 draw(s) of the seed's random stream until one passed).
name: room_166
floor_color: [167, 197, 165]
walls:
- name: wall_south
  center: [2.78, -2.05]
  size: [8.759, 0.1, 1.0]
- name: wall_north
  center: [2.78, 5.219]
  size: [8.759, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.585]
  size: [0.1, 7.369, 1.0]
- name: wall_east
  center: [7.109, 1.585]
  size: [0.1, 7.369, 1.0]
obstacles:
- name: obstacle_0
  center: [0.044, -1.435]
  size: [0.602, 0.517, 0.867]
  yaw: 0.32
  color: [52, 84, 219]
- name: obstacle_1
  center: [-0.952, -0.158]
  size: [1.494, 0.519, 0.431]
  yaw: 0.654
  color: [185, 151, 154]
- name: obstacle_2
  center: [3.77, 4.683]
  size: [1.183, 0.716, 0.712]
  yaw: -1.359
  color: [176, 203, 104]
- name: obstacle_3
  center: [4.629, 3.012]
  size: [1.101, 0.767, 0.487]
  yaw: 1.345
  color: [160, 162, 104]
- name: obstacle_4
  center: [4.857, 4.146]
  size: [0.955, 0.736, 0.652]
  yaw: -1.335
  color: [213, 204, 123]
- name: obstacle_5
  center: [1.231, 4.408]
  size: [1.115, 0.41, 0.42]
  yaw: -1.252
  color: [211, 177, 82]
targets:
- name: green
  center: [2.454, 3.204]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [4.582, 1.456]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [5.9, -1.341]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.308, y: 3.377, theta: -0.187, random_xy: 0.2, random_theta: 0.15}
