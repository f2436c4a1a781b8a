# crossing_social with distracted people (attention 0.2: on their phones). They avoid walls,
# obstacles and each other as before but see the robot late and weakly: they brush past
# it and walk into a robot standing in their way.
description: distracted social-force walkers (attention 0.2) crossing the route
world: config/worlds/track.yaml
people:
  - {name: man_by_black, radius: 0.2, height: 1.75, mode: static, path: [[5.15, 4.85]],
     color: [60, 80, 160]}
  - {name: walker_leg1, radius: 0.2, height: 1.70, mode: social, speed: 1.0, route: reverse,
     wait: 1.0, attention: 0.2, path: [[2.1, -1.6], [2.1, 1.0]], color: [180, 40, 40]}
  - {name: walker_leg2, radius: 0.2, height: 1.80, mode: social, speed: 0.9, route: reverse,
     wait: 1.5, attention: 0.2, path: [[4.2, 2.2], [4.6, -1.5]], color: [40, 140, 160]}
  - {name: walker_leg3, radius: 0.2, height: 1.65, mode: social, speed: 1.0, route: loop,
     attention: 0.2, path: [[3.9, 3.7], [6.2, 3.9], [6.0, 2.6], [4.6, 2.4]],
     color: [200, 160, 30]}
eval_seed: 0
episodes: 10
