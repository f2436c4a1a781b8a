# Safety-node tests: the robot starts at the origin facing +x; one person 4.0 m ahead of the
# camera walks away from it at 0.8 m/s (camera 0.1 m ahead of base_link, person radius 0.2 m).
name: person_leaving_4m
floor_color: [176, 170, 156]
walls:
  - {name: wall_south, center: [2.5, -3.05], size: [9.2, 0.1, 1.0]}
  - {name: wall_north, center: [2.5, 3.05], size: [9.2, 0.1, 1.0]}
  - {name: wall_west, center: [-2.05, 0.0], size: [0.1, 6.2, 1.0]}
  - {name: wall_east, center: [7.05, 0.0], size: [0.1, 6.2, 1.0]}
obstacles: []
targets:
  - {name: green, center: [5.5, 2.2], radius: 0.35, color: [0, 190, 0]}
  - {name: white, center: [5.5, -2.2], radius: 0.35, color: [250, 250, 250]}
  - {name: black, center: [-1.2, 2.2], radius: 0.35, color: [15, 15, 15]}
people:
  - {name: leaver, radius: 0.2, height: 1.75, mode: reverse, speed: 0.8, path: [[4.3, 0.0], [6.5, 0.0]],
     color: [60, 80, 160]}
start: {x: 0.0, y: 0.0, theta: 0.0}
