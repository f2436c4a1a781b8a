# DQN, the project's default (make run ALGO=dqn, make reproduce): the paper's DQN (paper/dqn.yaml)
# with the changes docs/results/learning_study.md measured as needed to learn the mission in
# 150 episodes, on task "default" (0.5 s control tick). The measured state: GPS x, y;
# odometry v and heading (dead reckoning from the start pose); IMU omega.
# Every key not listed takes its value from paper/dqn.yaml, then ekf_dqn_learning/config.py.
extends: paper/dqn.yaml
run:
  name: dqn
  randomize_start: true          # every episode starts around the start pose (world file)
  evaluate_after_training: true  # then 20 greedy episodes
  eval_episodes: 20
features:
  heading: true                  # sin, cos of yaw
  target_one_hot: true           # which target is next
  target_relative: true          # bearing (sin, cos) and distance of that target
  # The sonar ring's 16 ranges: with 3-step returns it lifted every study seed to >= 50 %
  # training success (10 of 10 against 8; 71.8 % mean against 62.9 %), the man beside the
  # black target no longer ends the low seeds' episodes (obstacle study, n_step_3_sonar).
  sonar: true
learning:
  gamma: 0.99                    # the paper's range is [0.95, 0.99]
epsilon:
  decay: 0.97                    # per episode: 0.22 at episode 50, floor 0.01 from 151
dqn:
  target_network: true
  target_sync_every: 500         # updates
  double_dqn: true
  loss: huber
  # 3-step returns: a contact's penalty reaches the state 1.5 s before it in one update, where
  # a turn can still miss the man beside the black target. On study seeds 100-109 training
  # success rose from 49.8 % to 62.9 % (>= 50 % in 8 of 10 seeds against 6), MA20 >= 7 by
  # episode 60 in 10 of 10 (8) and greedy >= 95 % in 10 of 10 (9):
  # docs/results/obstacle_study/learning_study_table.md.
  n_step: 3
validation:
  # Greedy validation rounds after episode 50, every 10 episodes and after the last (10
  # greedy episodes each, the same every round); the run hands on the best round's network
  # (checkpoints/selected.pt). On study seeds 100-109 this raised EKF-DQN(1)'s greedy success
  # from 85.5 % to 98.5 % (>= 95 % in 9 of 10 seeds against 6) with training unchanged:
  # docs/results/validation_study/validation_study.md.
  every: 10
  start: 50
  episodes: 10
