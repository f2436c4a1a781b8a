# The safety scenario suite with the track policy of the learner's default of 2026-12-22
# (EKF-DQN(1) with validation rounds, 3-step returns and the sonar in the state, trained on
# the empty track on the report seeds 0-4) and the node of that day (before turn_away_speed
# and the small classifier, pinned below). It asked whether the node's verdicts held for that
# policy; safety_suite.yaml (make safety-scenario) is the suite with today's node.
#   scripts/safety_suite.py config/experiments/safety_suite_default.yaml --jobs 2
# Results: docs/results/safety_suite_default/safety_suite.{md,json} and a figure per scenario.
description: the safety scenario suite, safety node off vs on, the track policy of today's default
runs_root: runs/safety_suite_default
results: docs/results/safety_suite_default
# The node as it was when these results were made: ssm/turn_away_speed came later (its
# default is 0.5 rad/s since config/experiments/safety_study_default/turn_away.yaml).
safety_params: {ssm: {turn_away_speed: 0.0}}
locator: near  # the full classifier these results were made with
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [0, 1, 2, 3, 4]}
