# DQN on the measured state s = [x, y, v_L, omega] (GPS, odometry, IMU): the paper literally
# (Table 1, Eq. 11), on task "paper" (0.1 s control tick).
# Every key not listed here takes its default from ekf_dqn_learning/config.py (DEFAULTS);
# src/ekf_dqn_learning/README.md lists them all.
algorithm: dqn
run:
  name: dqn
  seed: 0
  episodes: 150
features:
  source: measured
