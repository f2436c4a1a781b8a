# Does a faster exploration decay lift the seeds that miss issue 16's training bars under
# today's default? On the study seeds the default (validation rounds on, the `selected`
# group of validation_study.yaml, whose runs this spec shares) reaches training success
# >= 50 % in 6 of 10 seeds and MA20 >= 7 by episode 60 in 8 of 10. One change: epsilon
# x0.96 per episode instead of x0.97 (0.13 at episode 50 instead of 0.22).
#   scripts/experiments.py config/experiments/epsilon_study.yaml --jobs 2
#   scripts/study_report.py config/experiments/epsilon_study.yaml
# Rule, fixed before the runs: 0.96 is a candidate default only if it has more seeds at
# >= 50 % training success than `selected`, no fewer seeds with MA20 >= 7 by episode 60 and
# no fewer at >= 95 % greedy success. Adopting it means rerunning make reproduce and what
# depends on the default (not done in the session that ran this study).
# Seeds 0-4 are the report seeds (reproduce.yaml) and are never used here.
description: epsilon decay 0.96 against the default 0.97, study seeds 100-109
runs_root: runs/validation_study
results: docs/results/epsilon_study
eval_episodes: 20
groups:
  - {name: selected, label: "default (epsilon x0.97)", algo: study/select_by_validation,
     task: default, seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "the default recipe with validation rounds (validation_study.yaml's runs)"}
  - {name: epsilon_096, label: "epsilon x0.96", algo: study/epsilon_096, task: default,
     seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "epsilon x0.96 per episode instead of x0.97"}
