# Today's walkers of track_people.yaml: scripted, blind, back and forth across legs 1 and 2
# and round leg 3 forever, walking through a robot in their way. The worst case, kept as a
# stress test (a robot that stops for them is walked into).
description: scripted walkers crossing the route, blind to the robot
world: config/worlds/track_people.yaml   # walls, obstacles, targets, start and people
people_yield: false
eval_seed: 0      # the greedy episodes' seed (a policy of seed s is evaluated on eval_seed + s)
episodes: 10      # greedy episodes per policy seed and setting
