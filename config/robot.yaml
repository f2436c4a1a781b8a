# Pioneer 3-DX (simulator body and drive; the EKF may read the same file).
robot:
  wheel_radius: 0.0975      # m
  wheel_separation: 0.331   # m
  length: 0.455             # m, body box centred on base_link
  width: 0.381
  height: 0.237
  mass: 9.0                 # kg
  max_wheel_speed: 6.0      # rad/s; commands beyond are rejected
