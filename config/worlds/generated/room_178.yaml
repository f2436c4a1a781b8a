# A generated world: scripts/generate_worlds.py --seeds 178 (from
# ekf_dqn_experiments/world_generator.py; the seed alone decides every number here).
# One room, 7 boxes, three targets reachable from the start with 0.45 m to spare
# (194 draw(s) of the seed's random stream until one passed).
name: room_178
floor_color: [184, 166, 167]
walls:
- name: wall_south
  center: [3.15, -2.05]
  size: [9.501, 0.1, 1.0]
- name: wall_north
  center: [3.15, 4.266]
  size: [9.501, 0.1, 1.0]
- name: wall_west
  center: [-1.55, 1.108]
  size: [0.1, 6.416, 1.0]
- name: wall_east
  center: [7.851, 1.108]
  size: [0.1, 6.416, 1.0]
obstacles:
- name: obstacle_0
  center: [3.898, 4.138]
  size: [0.467, 0.616, 0.979]
  yaw: -0.955
  color: [171, 136, 125]
- name: obstacle_1
  center: [6.263, -1.018]
  size: [1.571, 0.784, 0.556]
  yaw: -0.17
  color: [202, 140, 179]
- name: obstacle_2
  center: [2.022, 1.039]
  size: [1.195, 0.375, 0.715]
  yaw: -0.275
  color: [165, 99, 70]
- name: obstacle_3
  center: [6.159, 1.712]
  size: [1.2, 0.552, 0.966]
  yaw: 1.439
  color: [163, 44, 141]
- name: obstacle_4
  center: [5.651, -1.578]
  size: [0.428, 0.727, 0.453]
  yaw: -0.988
  color: [170, 88, 66]
- name: obstacle_5
  center: [4.804, -0.161]
  size: [0.935, 0.394, 0.694]
  yaw: 0.339
  color: [42, 159, 161]
- name: obstacle_6
  center: [6.488, 2.267]
  size: [1.001, 0.719, 0.72]
  yaw: 1.086
  color: [43, 64, 188]
targets:
- name: green
  center: [0.643, 3.506]
  radius: 0.35
  color: [0, 190, 0]
- name: white
  center: [3.588, 2.344]
  radius: 0.35
  color: [250, 250, 250]
- name: black
  center: [6.073, 0.197]
  radius: 0.35
  color: [15, 15, 15]
start: {x: -0.238, y: 1.14, theta: 1.202, random_xy: 0.2, random_theta: 0.15}
