# The safety scenario suite with the node's defaults of 2026-12-24: ssm/turn_away_speed
# 0.5 rad/s and the small classifier (models/person_near_small/), both chosen on the study
# seeds (config/experiments/safety_study_default/, docs/results/safety_study_default/study.md),
# with today's default track policy on the report seeds 0-4. It shares the policies and the
# node-off evaluations of safety_suite_default.yaml (runs/safety_suite_default), whose node-on
# runs are the node before these two changes. Nothing is chosen on these seeds: they report
# the issue's goals per scenario (robot-caused contacts >= 90 % fewer, all contacts >= 50 %
# fewer, success down <= 10 points).
#   scripts/safety_suite.py config/experiments/safety_suite_turn_away.yaml --jobs 2
description: the safety scenario suite, safety node off vs on (turn_away, the small classifier), the track policy of today's default
runs_root: runs/safety_suite_turn_away
shared_root: runs/safety_suite_default
results: docs/results/safety_suite_turn_away
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [0, 1, 2, 3, 4]}
