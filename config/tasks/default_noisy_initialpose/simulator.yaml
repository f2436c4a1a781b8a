# Study task: "default" with initialpose = the start plus a N(0, 0.05 m / 0.05 rad) error
# (config/sim.yaml start_sigma_*) instead of the exact start the simulator reports by default.
control_period: 0.5
substeps: 25
max_steps: 150
# A sensor reports at most once a tick (the simulator enforces rate <= 1 / control_period).
gps: {rate: 2.0}
imu: {rate: 2.0}
wheel_odom: {rate: 2.0}
sonar: {rate: 2.0}
camera: {rate: 2.0}
initialpose_noise: true
