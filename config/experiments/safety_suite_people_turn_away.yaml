# The people-trained policy of safety_suite.yaml, retrained with today's defaults: EKF-DQN(1)'s
# default config of 2026-12-24 (validation rounds, 3-step returns, the sonar in the state)
# trained on crossing_social with the node of 2026-12-24 in the loop (ssm/turn_away_speed
# 0.5 rad/s, the small classifier), report seeds 0 and 1, then every scenario with the node
# off and on, 25 evaluation episodes per seed and setting (50 a cell). Nothing is chosen on
# these seeds: they report the issue's goals per scenario for the second kind of policy.
#   scripts/safety_suite.py config/experiments/safety_suite_people_turn_away.yaml --jobs 2
description: the safety scenario suite, safety node off vs on (turn_away, the small classifier), the people-trained policy of today's default
runs_root: runs/safety_suite_people_turn_away
results: docs/results/safety_suite_people_turn_away
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: people, label: trained on crossing_social with the safety node on,
     algo: ekf_dqn_p1, seeds: [0, 1], eval_episodes: 25, scenario: crossing_social,
     safety: true}
