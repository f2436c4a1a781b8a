# The learner's side, one change from turn_away_near_small.yaml (today's defaults; read
# baseline.yaml and turn_away.yaml first): the track policy trained with a cost of 0.05 a
# tick for any sonar range under 0.35 m (config/learner/study/proximity_penalty.yaml). The
# node is today's default, pinned as in turn_away_near_small.
#
# Question: on the report seeds most of the node's success cost is one track policy that
# passes people at 0.06 m and is held inside the node's 0.25 m; does a policy that pays for
# passing close keep its distance, so that the node costs it less, without losing its
# mission?
#
# Rule, fixed before the runs. A "yes" needs all of, against turn_away_near_small on the same
# study seeds:
#  - robot-caused contacts with the node 0 in every scenario;
#  - success with the node at most 10 points below success without it in every scenario;
#  - the policy's own mission kept: mean training success at least 67.4 % (the defaults'
#    72.4 minus 5 points) and greedy success on its own world >= 95 % for every seed;
#  - fewer timeouts with the node than the defaults' 20 (of 300 episodes);
#  - the median minimum separation without the node higher than the defaults' in
#    crossing_social (0.25 m) and standing (0.26 m).
# Even a yes does not change the default now: a reward change moves every learning result
# (Table 2, the obstacle and validation studies), so it would first need the learning
# study's ten seeds.
description: turn_away_near_small, with the track policy trained with a proximity penalty
runs_root: runs/safety_study_default/proximity_penalty
results: docs/results/safety_study_default/proximity_penalty
safety_params: {ssm: {turn_away_speed: 0.5}}
locator: near_small
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track with a proximity penalty,
     algo: study/proximity_penalty, seeds: [100, 101, 102, 103, 104]}
