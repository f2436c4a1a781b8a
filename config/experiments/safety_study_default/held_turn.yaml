# One change from turn_away_near_small.yaml (today's defaults; read baseline.yaml and
# turn_away.yaml first): ssm/turn_away_after 1.0 s. On the report seeds (runs of
# config/experiments/safety_suite.yaml) 8 of the 12 crossing_social timeouts with the node are
# one policy's (track seed 1), each held for about 60 ticks after its second target beside
# the man by the black target. There the policy asks by turns for forward-left and
# forward-right (0.122 m/s, +-0.147 rad/s); the node refuses the speed and lets each turn in
# place, so the robot dithers where it stands (the same policy times out 5, 4, 3 and 5 times in
# crowd, standing, dart_out and distracted). With turn_away_after, once every speed has been
# refused for 1.0 s in a row (two 0.5 s ticks), the node's own turn away (0.5 rad/s, no slack)
# replaces the learner's turns, kept the way it first went, until some speed is allowed.
# Rule, fixed before the runs: turn_away_after 1.0 becomes the default if, against
# turn_away_near_small on these seeds, robot-caused contacts stay 0 in every scenario, no
# scenario loses a goal it meets there, and fewer episodes time out. Otherwise it stays 0.
description: turn_away_near_small, then ssm/turn_away_after 1.0 s (held, the node's turn replaces the learner's)
runs_root: runs/safety_study_default/held_turn
shared_root: runs/safety_study_default
results: docs/results/safety_study_default/held_turn
safety_params: {ssm: {turn_away_speed: 0.5, turn_away_after: 1.0}}
locator: near_small
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [100, 101, 102, 103, 104]}
# First version: 27 timeouts against 20 (distracted 3 -> 8, crowd 10 -> 12; crossing_social
# 88 -> 90 % success), the same goals met, robot-caused 0, all contacts with distracted walkers
# 32 -> 29. In its timeouts 19 % of the ticks were "stopped for person": held, the node could
# turn neither way without slack, and the learner's own turn, which its slack allowed, was not
# taken either. The second version (the code now, and the results in docs/) keeps the
# learner's turn there; the rule is the same.
# Result of the second version (docs/results/safety_study_default/study.md): rejected,
# turn_away_after stays 0. 23 timeouts against 20 (crossing_social 5 -> 6, crowd 10 -> 12,
# distracted 3 -> 3), the same goals met, robot-caused 0; success with distracted walkers
# 30 -> 32 %, crowd 80 -> 76 %.
