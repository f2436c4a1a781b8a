# One change from fixed_tracks.yaml: ssm/standing_hypothesis true. Every track that moves is
# also judged standing where it is. Why: in safety_brake.test, with the first command judged
# over a longer reaction time, the node swung the robot left and right in front of a standing
# person; the near locator's point moved across them, their track took a sideways velocity
# of 0.55 m/s, the prediction walked them out of the robot's path, and a forward command
# went through unchanged 0.75 m from them. A person may also simply stop.
# Rule, fixed before the runs: standing_hypothesis becomes the default if, against
# fixed_tracks on these seeds, robot-caused contacts stay 0 in every scenario and no scenario
# loses a goal it meets there. Otherwise it stays off, and the hole is reported.
description: fixed_tracks, then ssm/standing_hypothesis true (a moving track is also judged standing)
runs_root: runs/safety_study_default/standing_hypothesis
shared_root: runs/safety_study_default
results: docs/results/safety_study_default/standing_hypothesis
safety_params: {ssm: {turn_away_speed: 0.5, standing_hypothesis: true}}
locator: near_small
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [100, 101, 102, 103, 104]}
