# make safety-scenario: every scenario of config/scenarios/ driven greedily by the same
# policies with the safety node off and on (same evaluation episodes), with the defaults of
# 2026-12-24: the node turns in place away from whoever refused a command
# (ssm/turn_away_speed) and classifies with the small classifier (models/person_near_small/),
# both chosen on the study seeds (config/experiments/safety_study_default/); the learner is
# EKF-DQN(1) with its default config (validation rounds, 3-step returns, the sonar in the
# state). Two kinds of policy, report seeds: trained on the empty track, and trained on
# crossing_social with the safety node in the loop. Each (policy, seed) drives each
# scenario's `episodes` greedy episodes per setting (or the policy's own `eval_episodes`), so
# a table cell pools 5 seeds x 10 = 50 episodes; the people policy had two seeds (one
# training with the node in the loop takes about 4 minutes here), 2 x 25 = 50 episodes, and
# five since 2026-12-24 (seeds 2-4 added before they ran, because two seeds of one kind
# disagreed on the study seeds), 5 x 25 = 125 episodes. Nothing is chosen on these seeds. Results: docs/results/safety_suite.{md,json} and
# docs/results/safety_suite/*.png. safety_suite_default.yaml is the node before that day.
description: the safety scenario suite, safety node off vs on, two policies
runs_root: runs/safety_suite
results: docs/results
# Pinned, so that these results stay what a rerun gives when the defaults move on.
safety_params: {ssm: {turn_away_speed: 0.5}}
locator: near_small
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: track, label: trained on the empty track, algo: ekf_dqn_p1, seeds: [0, 1, 2, 3, 4]}
  - {name: people, label: trained on crossing_social with the safety node on,
     algo: ekf_dqn_p1, seeds: [0, 1, 2, 3, 4], eval_episodes: 25, scenario: crossing_social,
     safety: true}
