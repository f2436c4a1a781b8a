# Issue 16 part 3 (b): one policy for many worlds. The default recipe trained on the
# twenty generated rooms 101-120 (config/learner/study/ekf_dqn_p1_multiworld.yaml), the world
# drawn per episode; greedy on the track after training, then on the held-out rooms 1-10:
#   OPENBLAS_NUM_THREADS=2 scripts/experiments.py config/experiments/multiworld.yaml
#   scripts/cross_world_eval.py config/experiments/multiworld.yaml
# (two BLAS threads: these runs were made with them, before the learner's one-thread default)
# 150 episodes is the recipe's default (7.5 per world); 450 asks whether more help.
description: the default recipe trained on twenty generated worlds, evaluated on held-out ones
runs_root: runs/multiworld
results: docs/results/multiworld
eval_episodes: 20
groups:
  - {name: multi_150, label: "20 worlds, 150 episodes", algo: study/ekf_dqn_p1_multiworld,
     task: default, seeds: [0], change: "run.training_worlds: rooms 101-120"}
  - {name: multi_450, label: "20 worlds, 450 episodes", algo: study/ekf_dqn_p1_multiworld,
     task: default, seeds: [0], episodes: 450,
     change: "run.training_worlds: rooms 101-120, 450 episodes"}
  # One change on multi_450: the sonar ring in the state; seed 100 besides (a study seed).
  - {name: multi_450_sonar, label: "20 worlds, 450 episodes, sonar",
     algo: study/ekf_dqn_p1_multiworld_sonar, task: default, seeds: [0, 100, 101, 102],
     episodes: 450,
     change: "multi_450 + features.sonar"}
  # One change on multi_450_sonar: an egocentric state (no map-frame x, y, no heading).
  # Study seeds 103 and 104 were added to this group and the sixty-room one afterwards, to
  # settle the sixty-room difference with six seeds.
  - {name: multi_450_egocentric, label: "20 worlds, 450 episodes, sonar, egocentric",
     algo: study/ekf_dqn_p1_multiworld_egocentric, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_sonar + features.position false, features.heading false"}
  # One change on multi_450_egocentric: twice the episodes.
  - {name: multi_900_egocentric, label: "20 worlds, 900 episodes, sonar, egocentric",
     algo: study/ekf_dqn_p1_multiworld_egocentric, task: default, seeds: [0, 100],
     episodes: 900, change: "multi_450_egocentric, 900 episodes"}
  # One change on multi_450_egocentric: sixty training rooms (101-160) instead of twenty.
  - {name: multi_450_egocentric_60, label: "60 worlds, 450 episodes, sonar, egocentric",
     algo: study/ekf_dqn_p1_multiworld_egocentric_60, task: default,
     seeds: [0, 100, 101, 102, 103, 104],
     episodes: 450, change: "multi_450_egocentric, training_worlds: rooms 101-160"}
  # One change on multi_450_egocentric_60: a hundred training rooms (101-169, 171-201). Run
  # with OPENBLAS_NUM_THREADS=2, as the groups above were (before the learner's one-thread
  # default), so that the seeds compare like for like.
  - {name: multi_450_egocentric_100, label: "100 worlds, 450 episodes, sonar, egocentric",
     algo: study/ekf_dqn_p1_multiworld_egocentric_100, task: default, seeds: [0, 100, 101, 102],
     episodes: 450, change: "multi_450_egocentric_60, training_worlds: rooms 101-169, 171-201"}
