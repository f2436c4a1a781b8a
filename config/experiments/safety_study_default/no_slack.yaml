# One change from turn_away_near_small.yaml (today's defaults; read baseline.yaml and
# turn_away.yaml first): ssm/slack 0. The slack lets a turn in place of the learner's sweep a
# corner up to 0.02 m closer to someone than standing still would. On the report seeds (runs
# of config/experiments/safety_suite.yaml) one policy, track seed 1, makes 25 of the track
# policies' 37 timeouts with the node: held about 0.6 m from the man by the black target, it
# asks by turns for forward-left and forward-right, the node refuses each speed and allows
# each turn in place by its slack, and the robot dithers there for about 30 s. With no slack a
# learner's turn that brings anyone closer at all is refused too, and the node's own turn away
# (which has never had slack) takes the way that leaves everyone more room. (turn_away_after,
# held_turn.yaml, replaced the learner's turns only after a hold, and timed out more.)
# Rule, fixed before the runs: slack 0 becomes the default if, against turn_away_near_small on
# these seeds, robot-caused contacts stay 0 in every scenario, no scenario loses a goal it
# meets there, and fewer episodes time out. Otherwise it stays 0.02.
description: turn_away_near_small, then ssm/slack 0 (no learner's turn in place may bring anyone closer)
runs_root: runs/safety_study_default/no_slack
shared_root: runs/safety_study_default
results: docs/results/safety_study_default/no_slack
safety_params: {ssm: {turn_away_speed: 0.5, slack: 0.0}}
locator: near_small
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [100, 101, 102, 103, 104]}
# Result (docs/results/safety_study_default/study.md): rejected, slack stays 0.02. 37 timeouts
# against 20; success with distracted walkers 30 -> 8 % (14 timeouts: that goal lost),
# crossing_social 88 -> 92 %, crowd 80 -> 70 %; robot-caused 0. The learner's turns need the
# slack to get out from beside walkers and walls.
