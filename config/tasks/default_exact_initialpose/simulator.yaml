# Study task: "default" with initialpose = the exact start pose (ground truth), as every run
# was before initialpose_noise became the default: the study's "start from truth" rows.
control_period: 0.5
substeps: 25
max_steps: 150
# A sensor reports at most once a tick (the simulator enforces rate <= 1 / control_period).
gps: {rate: 2.0}
imu: {rate: 2.0}
wheel_odom: {rate: 2.0}
sonar: {rate: 2.0}
camera: {rate: 2.0}
initialpose_noise: false
