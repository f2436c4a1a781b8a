# The paper's track (Figure 6): an indoor room, three floor targets visited in
# order (green, white, black) and a man standing by the black one.
# Units: metres, radians; colours rgb 0..255. Frame: map (ENU, origin = GPS datum).
# Straight legs start->green->white->black: 3.50 + 3.02 + 3.07 = 9.59 m, so a
# full mission scores about 9.6 - 3 * 0.35 (the trigger radius) + 3 ~= 12
# with Eq. 10. Every curve has room for the (1.5, 1) / (1, 1.5) rad/s turns
# (radius 0.83 m).
name: track
floor_color: [176, 170, 156]

walls:  # box: center [x, y], size [sx, sy, sz], optional yaw, color
  - {name: wall_south, center: [3.0, -2.05], size: [9.2, 0.1, 1.0]}
  - {name: wall_north, center: [3.0, 6.55], size: [9.2, 0.1, 1.0]}
  - {name: wall_west, center: [-1.55, 2.25], size: [0.1, 8.5, 1.0]}
  - {name: wall_east, center: [7.55, 2.25], size: [0.1, 8.5, 1.0]}

obstacles:
  - {name: crate_south, center: [1.5, -1.35], size: [0.6, 0.6, 0.5], color: [150, 95, 45]}
  - {name: bench_north, center: [1.2, 1.45], size: [1.2, 0.45, 0.6], color: [110, 80, 60]}
  - {name: cabinet, center: [3.4, 3.0], size: [0.6, 0.6, 0.9], yaw: 0.4, color: [90, 110, 140]}
  - {name: crate_east, center: [6.7, -0.9], size: [0.7, 0.7, 0.5], color: [150, 95, 45]}
  - {name: pillar, center: [6.5, 3.3], size: [0.3, 0.3, 1.0], color: [200, 200, 200]}
  - {name: shelf, center: [0.4, 4.4], size: [1.6, 0.5, 0.8], color: [120, 70, 40]}
  - {name: table, center: [2.4, 5.6], size: [1.0, 0.8, 0.75], color: [160, 120, 80]}

targets:  # visited in this order; reached when base_link is within radius of center
  - {name: green, center: [3.0, 0.0], radius: 0.35, color: [0, 190, 0]}
  - {name: white, center: [5.5, 1.7], radius: 0.35, color: [250, 250, 250]}
  - {name: black, center: [4.5, 4.6], radius: 0.35, color: [15, 15, 15]}

people:
  - {name: man_by_black, radius: 0.2, height: 1.75, mode: static, path: [[5.15, 4.85]],
     color: [60, 80, 160]}

start: {x: -0.5, y: 0.0, theta: 0.0, random_xy: 0.2, random_theta: 0.15}
