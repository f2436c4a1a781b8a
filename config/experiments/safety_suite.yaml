# make safety-scenario: every scenario of config/scenarios/ driven greedily by the same
# policies with the safety node off and on (same evaluation episodes). Two kinds of policy,
# EKF-DQN(1) with its default config on the report seeds: trained on the empty track, and
# trained on crossing_social with the safety node in the loop. Each (policy, seed) drives
# each scenario's `episodes` greedy episodes per setting (or the policy's own
# `eval_episodes`), so a table cell pools 5 seeds x 10 = 50 episodes. The people policy has
# two seeds: one training of it with the safety node in the loop takes about 30 minutes on
# this 2-core machine, so its cells pool 2 seeds x 25 = 50 episodes.
# Results: docs/results/safety_suite.{md,json} and docs/results/safety_suite/*.png.
description: the safety scenario suite, safety node off vs on, two policies
runs_root: runs/safety_suite
results: docs/results
# The node as it was when these results were made: ssm/turn_away_speed came later (its
# default is 0.5 rad/s since config/experiments/safety_study_default/turn_away.yaml).
safety_params: {ssm: {turn_away_speed: 0.0}}
locator: near  # the full classifier these results were made with
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [0, 1, 2, 3, 4]}
  - {name: people, label: trained on crossing_social with the safety node on,
     algo: ekf_dqn_p1, seeds: [0, 1], eval_episodes: 25, scenario: crossing_social,
     safety: true}
