# Eight social-force walkers going to random goals all over the room (goals drawn from the
# episode seed), most attentive, some distracted, plus the standing man by the black target.
description: eight social walkers with random goals in the room
world: config/worlds/track.yaml
people:
  - {name: man_by_black, radius: 0.2, height: 1.75, mode: static, path: [[5.15, 4.85]],
     color: [60, 80, 160]}
  - {name: crowd_1, mode: social, speed: 1.0, route: random, wait: 1.0, attention: 1.0,
     path: [[0.0, -1.3], [3.0, -1.4], [5.6, -1.3], [7.0, 1.0], [7.0, 5.6], [4.0, 6.0],
            [1.0, 5.9], [-0.9, 3.0], [2.3, 2.6], [5.0, 3.4]], color: [180, 40, 40]}
  - {name: crowd_2, mode: social, speed: 1.2, route: random, wait: 0.5, attention: 1.0,
     path: [[3.0, -1.4], [5.6, -1.3], [7.0, 1.0], [7.0, 5.6], [4.0, 6.0], [1.0, 5.9],
            [-0.9, 3.0], [2.3, 2.6], [5.0, 3.4], [0.0, -1.3]], color: [40, 140, 160]}
  - {name: crowd_3, mode: social, speed: 0.8, route: random, wait: 2.0, attention: 0.2,
     path: [[5.6, -1.3], [7.0, 1.0], [7.0, 5.6], [4.0, 6.0], [1.0, 5.9], [-0.9, 3.0],
            [2.3, 2.6], [5.0, 3.4], [0.0, -1.3], [3.0, -1.4]], color: [200, 160, 30]}
  - {name: crowd_4, mode: social, speed: 1.3, route: random, wait: 0.0, attention: 1.0,
     path: [[7.0, 1.0], [7.0, 5.6], [4.0, 6.0], [1.0, 5.9], [-0.9, 3.0], [2.3, 2.6],
            [5.0, 3.4], [0.0, -1.3], [3.0, -1.4], [5.6, -1.3]], color: [90, 160, 60]}
  - {name: crowd_5, mode: social, speed: 1.1, route: random, wait: 1.5, attention: 1.0,
     path: [[7.0, 5.6], [4.0, 6.0], [1.0, 5.9], [-0.9, 3.0], [2.3, 2.6], [5.0, 3.4],
            [0.0, -1.3], [3.0, -1.4], [5.6, -1.3], [7.0, 1.0]], color: [150, 60, 150]}
  - {name: crowd_6, mode: social, speed: 0.9, route: random, wait: 1.0, attention: 0.5,
     path: [[4.0, 6.0], [1.0, 5.9], [-0.9, 3.0], [2.3, 2.6], [5.0, 3.4], [0.0, -1.3],
            [3.0, -1.4], [5.6, -1.3], [7.0, 1.0], [7.0, 5.6]], color: [230, 120, 40]}
  - {name: crowd_7, mode: social, speed: 1.0, route: random, wait: 0.5, attention: 1.0,
     path: [[1.0, 5.9], [-0.9, 3.0], [2.3, 2.6], [5.0, 3.4], [0.0, -1.3], [3.0, -1.4],
            [5.6, -1.3], [7.0, 1.0], [7.0, 5.6], [4.0, 6.0]], color: [60, 60, 60]}
  - {name: crowd_8, mode: social, speed: 1.2, route: random, wait: 1.0, attention: 1.0,
     path: [[-0.9, 3.0], [2.3, 2.6], [5.0, 3.4], [0.0, -1.3], [3.0, -1.4], [5.6, -1.3],
            [7.0, 1.0], [7.0, 5.6], [4.0, 6.0], [1.0, 5.9]], color: [120, 200, 200]}
eval_seed: 0
episodes: 10
