# Does keeping the best validated network instead of the final one make the greedy policy
# reliable? (docs/results/validation_study/). The default recipe and the same recipe with
# validation rounds (config/learner/study/select_by_validation.yaml) on the same study seeds
# 100-109: training is the same episode for episode (validation does not learn or draw), so
# the groups differ only in the network the 20 greedy evaluation episodes drive.
#   scripts/experiments.py config/experiments/validation_study.yaml --jobs 2
#   scripts/study_report.py config/experiments/validation_study.yaml
# Seeds 0-4 are the report seeds (reproduce.yaml) and are never used here.
description: the final network against the validation-selected one, study seeds 100-109
runs_root: runs/validation_study
results: docs/results/validation_study
eval_episodes: 20
groups:
  - {name: final, label: "final network", algo: study/final_network, task: default,
     seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "the default: the network after the last episode"}
  - {name: selected, label: "validation-selected network", algo: study/select_by_validation,
     task: default, seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "validation every 10 episodes from 50, 10 greedy episodes a round; the best round's network"}
  # Added after the first two groups (and after make reproduce with 10-episode rounds, whose
  # seed 2 lost 15 points to a round that won 10 of 10): 20 episodes a round. The rule, fixed
  # before these runs: dqn.yaml takes 20 if this group has more seeds at >= 95 % greedy
  # success than `selected` and a mean greedy success not lower; otherwise it keeps 10.
  # Result: the same greedy success in every seed (98.5 %, 9 of 10 at >= 95 %; seed 102
  # again picks the round after episode 70, 20 of 20 there, 85 % in evaluation): 10 kept.
  - {name: selected_20, label: "validation-selected network, 20 episodes a round",
     algo: study/select_by_validation_20, task: default,
     seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "selected with 20 greedy episodes a validation round instead of 10"}

