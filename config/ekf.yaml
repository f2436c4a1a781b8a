# ekf_node parameters (private namespace). Every key, its type, default and meaning:
# src/ekf_dqn_estimation/README.md. Types are strict (2.0 is not an integer, "1.0" is not a
# number) and ranges checked: ekf_node exits with an error naming a bad parameter.

mode: lockstep            # lockstep (sim, tests: one output per tick) | event (live / bag data)
map_frame: map
odom_frame: odom
base_frame: base_link
publish_tf: true          # map -> odom from the EKF pose and wheel_odom's odom -> base_link pose
queue_size: 1000          # subscriber queues; large so bursts are buffered, never dropped
diagnostics_period: 1.0   # wall seconds between diagnostics messages

# The GPS datum (the map origin): `datum: auto` takes the first valid fix (published latched
# on ekf/datum); {latitude, longitude, altitude} fixes it. The stack loads config/datum.yaml
# (shared with the simulator and the learner) after this file. Required (ekf.launch datum:=auto
# sets auto).

time:                     # event mode only (lockstep: the simulator owns time)
  future_tolerance: 1.0   # s a message may be stamped ahead of the clock; beyond: rejected, counted
  jump_back_tolerance: 0.5  # s the clock may step back; beyond (bag loop): the filter resets

# Drive limits (robot/wheel_radius, robot/wheel_separation, robot/max_wheel_speed) come from
# config/robot.yaml loaded as ~robot; a cmd_vel needing a wheel speed beyond them is rejected.
# Unset = no limit check (NaN / Inf are always rejected).

prediction:
  horizon: 3              # P: states 1..P ticks ahead in ekf/prediction (EKF-DQN(1) to (3))
  period: 0.1             # s between horizons (the control period); the stack replaces it by
                          # the name simulator/control_period, so the tick is set once

event:
  publish_rate: 0.0       # Hz of sim/ROS time; 0 = publish after every measurement
  reorder_window: 0.05    # s of message time held to apply topics in stamp order; 0 = none
  flush_timeout: 0.05     # wall s without any input before the window is applied anyway (end of a bag)

lockstep:
  stall_warning: 5.0      # wall seconds without a complete tick before warning what is missing

manifest:                 # names in MissionStatus.sensors for each input
  initialpose: initialpose
  gps: gps/fix
  imu: imu/data
  wheel_odom: wheel_odom

# Motion model: the held command drives v, omega (first-order lag), the pose follows the arc;
# without one the model is constant velocity.
command:
  enabled: auto           # auto: only while fresh (lockstep: always) | true | false
  timeout: 0.5            # s of message time a command stays fresh (auto)
  time_constant: 0.0      # s; 0 = base reaches the command within one prediction
  v_sigma: 0.05           # m/s, actual minus commanded speed
  omega_sigma: 0.05       # rad/s
process_noise:            # random-walk spectral densities, unit^2/s
  x: 1.0e-4
  y: 1.0e-4
  yaw: 1.0e-4
  v: 1.0e-2
  omega: 1.0e-2
  v_without_command: 0.1   # v, omega of the constant-velocity model (no fresh command): they
  omega_without_command: 0.3  # also absorb the accelerations a command would have explained
min_variance: 1.0e-9      # floor of every variance (state and measurements)

initial:                  # prior until initialpose / the first GPS fix
  x: 0.0
  y: 0.0
  yaw: 0.0
  sigma_xy: 10.0
  sigma_yaw: 3.14159
  sigma_v: 0.5
  sigma_omega: 0.5

initialpose:
  enabled: true
# fuse: what each sensor contributes, [x, y, yaw, v, omega] (robot_localization-style mask).
# Sensor data is rotated from its header.frame_id (odometry: child_frame_id) into
# base_frame through tf2; a missing transform drops the message in event mode, lockstep waits.
gps:
  enabled: true
  fuse: [true, true, false, false, false]     # x, y (of base_link: the antenna offset is removed)
  sigma: 0.0              # m; > 0 overrides the message covariance
  sigma_if_unknown: 1.0   # m; used when position_covariance_type is UNKNOWN
  gate: 13.82             # squared Mahalanobis distance (chi2 2 dof, 99.9 %)
  reinit_after: 10        # fixes in a row failing the gate before the position is re-taken from GPS; 0 = never
imu:
  enabled: true
  fuse: [false, false, true, false, true]     # yaw (when orientation_covariance[0] != -1), yaw rate
  yaw_rate_sigma: 0.0     # rad/s; > 0 overrides
  yaw_sigma: 0.0          # rad; > 0 overrides
  gate: 13.82             # yaw + yaw rate (2 dof, chi2 99.9 %)
  rate_gate: 10.83        # one of yaw, yaw rate alone (e.g. no orientation; 1 dof, chi2 99.9 %)
wheel_odom:
  enabled: true
  fuse: [false, false, false, true, true]     # v, omega (the pose always feeds map -> odom)
  v_sigma: 0.0            # m/s; > 0 overrides
  omega_sigma: 0.0        # rad/s; > 0 overrides
  gate: 13.82             # v + omega, chi2 2 dof, 99.9 %
  gate_1dof: 10.83        # v or omega alone, chi2 1 dof, 99.9 %
