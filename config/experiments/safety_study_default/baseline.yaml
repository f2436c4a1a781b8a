# The safety node with today's default track policy, on the study seeds (scripts/safety_suite.py;
# compared by scripts/safety_study_report.py --study safety_study_default). Question: why does
# the node make episodes of today's policy time out (dart_out 98 -> 86 % on the report seeds,
# docs/results/safety_suite_default/), and does one change to the node remove those timeouts
# without giving back robot-caused contacts? Policies: EKF-DQN(1), today's default config
# (validation rounds, 3-step returns, the sonar in the state), trained on the empty track on
# the study seeds 100-104; evaluation seeds 100-104, apart from the report's 0-4. This file is
# the baseline (the node's defaults when the study began, before ssm/turn_away_speed, pinned
# to them); every variant is one change from it or from the variant its name starts with,
# and shares its policies and node-off evaluations (runs/safety_study_default).
description: safety node with today's default policy, study seeds, baseline (the node's defaults before turn_away)
runs_root: runs/safety_study_default/baseline
shared_root: runs/safety_study_default
results: docs/results/safety_study_default/baseline
safety_params: {ssm: {turn_away_speed: 0.0}}  # the node's defaults before turn_away
locator: near  # the full classifier these results were made with
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [100, 101, 102, 103, 104]}
