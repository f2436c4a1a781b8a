# One change from turn_away_near_small.yaml (today's defaults; read baseline.yaml and
# turn_away.yaml first): blank_depth "sonar". The depth camera reads nothing nearer than
# 0.5 m (config/sensors.yaml), so a robot that turns in place with its nose close to a wall
# gets frames with no valid depth pixel. The node has treated those as bad frames and braked
# (the fail-safe), and a braked robot cannot turn away, so it stays facing the wall until the
# episode times out: in the report seeds' suite (runs of config/experiments/safety_suite.yaml)
# 8 of the 43 timeouts with the node held such a stop for 10 ticks or more (3 of 12 in
# crossing_social, 2 of 3 for the people-trained policy with distracted walkers), and on these
# study seeds 3 of the 20. With "sonar" such a frame is a camera that works and sees nothing
# it can measure: no forward motion is allowed, and the learner's turn, backing away and the
# node's turn away are judged on the sonar ring, every return in the camera's view counted
# as unlabelled (possibly a person).
# Rule, fixed before the runs: "sonar" becomes the default if, against turn_away_near_small on
# these seeds, robot-caused contacts stay 0 in every scenario, no scenario loses a goal it
# meets there, and fewer episodes time out. Otherwise "brake" stays, and this file says why.
description: turn_away_near_small, then blank_depth sonar (a frame with no valid depth refuses driving on; the sonar judges the rest)
runs_root: runs/safety_study_default/blank_sonar
shared_root: runs/safety_study_default
results: docs/results/safety_study_default/blank_sonar
safety_params: {ssm: {turn_away_speed: 0.5}, blank_depth: sonar}
locator: near_small
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [100, 101, 102, 103, 104]}
# Result (docs/results/safety_study_default/study.md): rejected, "brake" stays. 22 timeouts
# against 20 (distracted 3 -> 4, crowd 10 -> 11), the same goals met, robot-caused 0. The
# episodes held facing a wall stayed held: with the nose about 0.14 m from the wall and sonar
# returns on both front corners, the learner's own turn one way (0.147 rad/s, allowed) and the
# node's turn away the other (0.5 rad/s) alternated, and the heading never left about
# -0.3..+0.2 rad, so the view never cleared. Those episodes had ended on a contact with a
# person without the node.
