# A person stands in leg 1 for 10 s (the robot reaches them after about 4 s), then walks
# away to the side, around the robot if it is in the way (attention 1).
description: a person stands in the route for 10 s, then walks away
world: config/worlds/track.yaml
people:
  - {name: man_by_black, radius: 0.2, height: 1.75, mode: static, path: [[5.15, 4.85]],
     color: [60, 80, 160]}
  - {name: standing, radius: 0.2, height: 1.75, mode: social, speed: 1.0, route: once,
     wait: 10.0, attention: 1.0, path: [[1.6, 0.05], [0.4, 0.9]], color: [180, 40, 40]}
eval_seed: 0
episodes: 10
