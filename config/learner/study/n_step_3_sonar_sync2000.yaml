# Today's default (3-step returns and the sonar, as n_step_3_sonar.yaml) with the target
# network synced every 2000 updates instead of 500: one change, asked because the slower sync
# lifted the multi-world policy on held-out rooms by 8.8 points on the study seeds and 7.0 on
# the report seeds (docs/results/multiworld_sync2000/, multiworld_report_sync2000/). A
# 150-episode run makes about 14,000 updates: 7 syncs instead of 28.
extends: n_step_3_sonar.yaml
run:
  name: n_step_3_sonar_sync2000
dqn:
  target_sync_every: 2000
