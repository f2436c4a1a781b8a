# Task "default" (make run, make reproduce): one control tick is 0.5 s of sim time, so an
# action visibly changes the heading (a turn action: 0.07 rad a tick instead of 0.015) and a
# full mission is ~100 decisions instead of ~500. Same physics step (25 x 0.02 s); an
# episode is at most 75 s of sim time (task paper: 600 x 0.1 s = 60 s).
# Why: docs/results/learning_study.md.
control_period: 0.5
substeps: 25
max_steps: 150
# A sensor reports at most once a tick (the simulator enforces rate <= 1 / control_period).
gps: {rate: 2.0}
imu: {rate: 2.0}
wheel_odom: {rate: 2.0}
sonar: {rate: 2.0}
camera: {rate: 2.0}
