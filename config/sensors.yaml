# Simulated sensors (simulator_node); the GPS datum (map origin) is config/datum.yaml.
# rate in Hz; a sensor is due on ticks k % round(1/(rate*period)) == 0.
gps:
  enabled: true
  rate: 5.0
  sigma_horizontal: 0.25    # m per axis (east, north)
  sigma_vertical: 0.5       # m
  bias_east: 0.0
  bias_north: 0.0
  dropout: 0.0              # probability a due fix is skipped
  antenna_height: 0.5       # m, gps_link above base_link
  antenna_x: 0.0            # m, gps_link in base_link (the fix is the antenna's position)
  antenna_y: 0.0
imu:
  enabled: true
  rate: 10.0
  gyro_sigma: 0.01          # rad/s
  gyro_bias_initial: 0.002  # rad/s, sigma of the bias at reset
  gyro_bias_walk: 0.0005    # rad/s/sqrt(s)
  accel_sigma: 0.05         # m/s^2
  dropout: 0.0
  mount_x: 0.0              # imu_link in base_link, m; data on imu_link's axes (REP-145)
  mount_y: 0.0
  mount_z: 0.15
  mount_roll: 0.0           # rad, fixed axes X-Y-Z (a sideways IMU: roll 1.5708, yaw 1.5708)
  mount_pitch: 0.0
  mount_yaw: 0.0
wheel_odom:
  enabled: true
  rate: 10.0
  slip_sigma: 0.02          # relative error of each wheel's rotation
sonar:
  enabled: true
  rate: 10.0
  min_range: 0.15           # m
  max_range: 5.0            # m; also the reading when nothing echoes
  sigma: 0.01               # m
  dropout: 0.0              # probability of a missed echo
  beam_width_deg: 15.0
  rays_per_sonar: 1
  height: 0.19              # m above the floor
camera:
  enabled: true
  rate: 10.0
  width: 80
  height: 60
  hfov_deg: 57.0
  vfov_deg: 43.0
  mount_x: 0.10             # camera_link in base_link, m
  mount_y: 0.0
  mount_z: 0.35
  min_depth: 0.5            # m; nearer or farther reads NaN
  max_depth: 4.5
  depth_noise_scale: 1.0    # x (1.2 mm + 1.9 mm (z - 0.4)^2)
  hole_probability: 0.01
