# Why do some seeds miss issue 16's training bar (>= 50 % training success)? On the study
# seeds the default's training episodes 50-149 end on the man standing beside the black
# target 2-22 times per seed, and on walls 2-36 times (scripts/episode_endings.py on
# epsilon_study.yaml); the seeds below the bar meet him most (102: 22, 106: 18) or the
# wall (104: 36), and epsilon x0.96's worst seeds meet him 46 and 41 times.
# Two changes, each one change on today's default, each aimed at that cause:
# - sonar: the sonar ring's 16 ranges in the state, so he and the walls can be seen;
# - collision_penalty_2: a contact costs 2 instead of 1, so hitting him after two targets
#   returns less than stopping short of him.
#   scripts/experiments.py config/experiments/obstacle_study.yaml --jobs 2
#   scripts/study_report.py config/experiments/obstacle_study.yaml --against selected
#   scripts/episode_endings.py config/experiments/obstacle_study.yaml
# Rule, fixed before the runs (the epsilon study's): a change is a candidate default only if
# it has more seeds at >= 50 % training success than `selected`, no fewer seeds with MA20 >= 7
# by episode 60 and no fewer at >= 95 % greedy success. Seeds 0-4 are the report seeds
# (reproduce.yaml) and are never used here.
# Outcome: sonar and 3-step returns both pass; 3-step returns is at least as good on each of
# the rule's counts, better on one (MA20 by 60: 10 of 10 against 8) and in mean training
# success (62.9 % against 53.7 %), so dqn.yaml took it. The other groups' configs keep one-step returns
# (dqn.n_step: 1), the default when they ran, so this spec reproduces.
description: seeing obstacles (sonar) or paying more for hitting them, study seeds 100-109
runs_root: runs/validation_study
results: docs/results/obstacle_study
eval_episodes: 20
groups:
  - {name: selected, label: "default", algo: study/select_by_validation, task: default,
     seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "the default recipe with validation rounds (validation_study.yaml's runs)"}
  - {name: sonar, label: "sonar in the state", algo: study/sonar, task: default,
     seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "the sonar ring's 16 ranges added to the state"}
  - {name: collision_penalty_2, label: "collision penalty 2", algo: study/collision_penalty_2,
     task: default, seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "a collision costs 2 instead of 1"}
  # Added after the first two groups were started, before any n-step run: 3-step returns,
  # one change on the default, the same rule. A contact's penalty then reaches the state
  # three ticks (1.5 s) before it in one update, where a turn can still miss the man.
  - {name: n_step_3, label: "3-step returns", algo: study/n_step_3, task: default,
     seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "3-step returns (dqn.n_step: 3) instead of one-step"}
  # Added after the four groups above had finished and 3-step returns had become the default:
  # the sonar on top of them, one change on the new default (n_step_3). Rule, fixed before
  # its runs: the one above with n_step_3 in place of `selected` (more seeds at >= 50 %
  # training success than n_step_3's 8, no fewer with MA20 >= 7 by episode 60 (10) or at
  # >= 95 % greedy success (10)).
  - {name: n_step_3_sonar, label: "3-step returns + sonar", algo: study/n_step_3_sonar,
     task: default, seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "n_step_3 + the sonar ring's 16 ranges in the state"}
  # Outcome: 10 of 10 seeds at >= 50 % training success (66.7-76.7 %), MA20 by 60 and greedy
  # >= 95 % in 10 of 10: it passes, and dqn.yaml took the sonar too.
  #   scripts/study_report.py config/experiments/obstacle_study.yaml --against n_step_3 \
  #     --out docs/results/obstacle_study/against_n_step_3.md
