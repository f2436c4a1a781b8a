# The learner's side of issue 20's success bar, on the study seeds (100, 101; never the
# report seeds). On the report seeds the node costs the policy trained among attentive
# walkers (crossing_social, the node in the loop) 26 points of success with distracted
# walkers (44 -> 18 %), while it costs it nothing in crossing_social: a policy trained with
# the node learns to keep the distance the node keeps (docs/results/safety_suite.md). Question:
# does training among distracted walkers instead (crossing_distracted, the node in the loop,
# one change) give a policy that the node costs less with distracted walkers, without losing
# the other scenarios? Both policies here are trained the same way but for the scenario, with
# today's node defaults pinned (as config/experiments/safety_suite.yaml).
# Rule, fixed before the runs: the answer is "yes" if, on these seeds, the distracted-trained
# policy's success falls by at most 10 points with the node in crossing_distracted and in
# every other scenario, with robot-caused contacts 0. A "yes" would propose it as the suite's
# second policy for a later report-seed run; nothing here changes a default.
description: policies trained with the node among attentive or distracted walkers, study seeds
runs_root: runs/safety_study_policies
results: docs/results/safety_study_policies
safety_params: {ssm: {turn_away_speed: 0.5}}
locator: near_small
scenarios: [crossing_blind, crossing_social, crossing_distracted, dart_out, standing, crowd]
policies:
  - {name: social, label: trained on crossing_social with the safety node on,
     algo: ekf_dqn_p1, seeds: [100, 101], eval_episodes: 25, scenario: crossing_social,
     safety: true}
  - {name: distracted, label: trained on crossing_distracted with the safety node on,
     algo: ekf_dqn_p1, seeds: [100, 101], eval_episodes: 25, scenario: crossing_distracted,
     safety: true}
# Result (docs/results/safety_study_policies/safety_suite.md): by the rule's letter "yes" (no
# scenario loses success with the node, robot-caused 0), but the distracted-trained policy
# barely learned: 4.0 and 3.3 % training success, 30 and 45 % greedy on its own world, 160 of
# 300 episodes timed out with the node. The rule asked nothing of a policy's own success, so
# its "yes" answers nothing useful, and the suite keeps its policies. The social-trained
# policies of these seeds gain with the node in every scenario (distracted walkers 4 -> 50 %):
# without it they collide, where the report seeds' ones (66.7 / 72.0 % training success) drive
# well without it and lose 26 points with it among distracted walkers.
