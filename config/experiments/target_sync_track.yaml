# Does the track's default want the slower target sync the multi-world recipe took? One change
# (dqn.target_sync_every: 2000 instead of 500) on today's default (n_step_3_sonar, whose
# obstacle-study runs are shared: same runs_root, one BLAS thread as they were), study seeds
# 100-109, 150 episodes on the track:
#   scripts/experiments.py config/experiments/target_sync_track.yaml --jobs 2
#   scripts/study_report.py config/experiments/target_sync_track.yaml --against n_step_3_sonar
# Rule, fixed before the runs: the default already meets each of issue 16's bars in 10 of 10
# seeds (>= 50 % training success, MA20 >= 7 by episode 60, >= 95 % greedy success), so the
# slower sync is a candidate default only if it meets each bar in no fewer seeds (10) and its
# mean training success is higher with a paired t-test p < 0.05. Seeds 0-4 are the report
# seeds and are never used here.
# Outcome (docs/results/target_sync_track/learning_study_table.md): training success 48.5 %
# against 71.8 % (-23.3 points, paired p = 0.0002), >= 50 % in 4 of 10 seeds, MA20 >= 7 by
# episode 60 in 2 of 10, greedy >= 95 % in 10 of 10: not a candidate; the default keeps 500.
description: the track's default with the target network synced every 500 and 2000 updates, study seeds 100-109
runs_root: runs/validation_study
results: docs/results/target_sync_track
eval_episodes: 20
groups:
  - {name: n_step_3_sonar, label: "3-step returns + sonar (the default), target sync 500",
     algo: study/n_step_3_sonar, task: default,
     seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "n_step_3 + the sonar ring's 16 ranges in the state"}
  - {name: n_step_3_sonar_sync2000, label: "the default, target sync 2000",
     algo: study/n_step_3_sonar_sync2000, task: default,
     seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109],
     change: "n_step_3_sonar + dqn.target_sync_every: 2000"}
