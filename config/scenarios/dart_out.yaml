# A person waits out of sight beside the bench north of leg 1 and steps out across the route
# when the robot comes within 3 m of them, so they enter the route when the robot is about
# 1-2 m away: outside the camera's 57 degree view until late. In a hurry (attention 0.3).
description: a person steps out from behind the bench into leg 1 as the robot approaches
world: config/worlds/track.yaml
people:
  - {name: man_by_black, radius: 0.2, height: 1.75, mode: static, path: [[5.15, 4.85]],
     color: [60, 80, 160]}
  - {name: darting, radius: 0.2, height: 1.70, mode: social, speed: 1.3, route: once,
     attention: 0.3, trigger_distance: 3.0, path: [[2.0, 1.9], [2.0, -0.8]],
     color: [180, 40, 40]}
eval_seed: 0
episodes: 10
