# simulator_node (ekf_dqn_sim) parameters, loaded into the node's private
# namespace together with robot.yaml and sensors.yaml. Defaults and meaning:
# src/ekf_dqn_sim/README.md. world_file is set by the launch file.
mode: lockstep              # lockstep | realtime
control_period: 0.1         # s of sim time per control tick
substeps: 5                 # fixed Bullet steps per tick
max_steps: 600              # ticks before an episode ends as timeout
seed: 0                     # seed of the first episode (sim/reset sets later ones)
randomize_start: false      # first episode: draw the start around the world's start
real_time_factor: 1.0       # realtime: sim seconds per wall second
realtime_auto_reset: true   # realtime: start the next episode when one ends
lockstep_timeout: 5.0       # wall s without a command before a (single) stall warning
lockstep_timeout_exit: false  # exit with code 3 instead of waiting on
wait_for_subscriber: true   # lockstep: publish tick 0 once mission/status has a subscriber
publish_tf: true            # odom -> base_link from wheel odometry
map_frame: map
odom_frame: odom
base_frame: base_link
start_sigma_xy: 0.05        # m, initialpose covariance (and its error, with initialpose_noise)
start_sigma_theta: 0.05     # rad
initialpose_noise: true     # initialpose = start + N(0, start_sigma_*): a robot put down by hand on a
                            # marked start; false: the exact start (ground truth, tests only)
people_yield: false         # true: people wait while their next step would touch the robot
