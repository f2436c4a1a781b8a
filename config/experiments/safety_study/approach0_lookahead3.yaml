# The safety node's parameter study (scripts/safety_study_report.py): the suite's six
# scenarios on the study seeds 100-102 (policies trained on the empty track with the default
# EKF-DQN(1) config; evaluation seeds 100-102, apart from the report's 0-4). One variant per
# file, each one change from this baseline (the node's defaults); all variants share the
# policies and the node-off evaluations of runs/safety_study.
description: approach0, then ssm/lookahead 3 s
runs_root: runs/safety_study/approach0_lookahead3
shared_root: runs/safety_study
results: docs/results/safety_study/approach0_lookahead3
safety_params: {ssm: {person_approach_speed: 0.0, lookahead: 3.0, turn_away_speed: 0.0}}
locator: near  # the full classifier these results were made with
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [100, 101, 102]}
