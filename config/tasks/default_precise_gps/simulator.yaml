# Study task: "default" with a GPS of sigma 0.05 m instead of 0.25 m (sensors.yaml), to
# measure how much of DQN's gap to EKF-DQN is the measured position's noise.
control_period: 0.5
substeps: 25
max_steps: 150
# A sensor reports at most once a tick (the simulator enforces rate <= 1 / control_period).
imu: {rate: 2.0}
wheel_odom: {rate: 2.0}
sonar: {rate: 2.0}
camera: {rate: 2.0}
gps: {rate: 2.0, sigma_horizontal: 0.05}
