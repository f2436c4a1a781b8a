# Safety-node tests: the robot starts at the origin facing +x; a blind walker comes at it from
# the front left (50 degrees, outside the camera's 57 degree view) at 0.6 m/s along the beam of
# the left sonar, turns 0.6 m short of it and walks back. Only the sonar sees them come; a robot
# that drives on meets them, one that slows lets them turn.
name: person_from_side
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
  - {name: walker, radius: 0.2, height: 1.75, mode: reverse, speed: 0.6, path: [[1.44, 1.65], [0.54, 0.58]],
     color: [60, 80, 160]}
start: {x: 0.0, y: 0.0, theta: 0.0}
