#include "ekf_dqn_sim/ros_params.h"

#include <stdexcept>

namespace ekf_dqn_sim {
namespace {

template <typename T>
void get(const ros::NodeHandle& nh, const std::string& name, T& value) {
  // param() keeps the core's default when the parameter is absent, so the
  // defaults live in one place (the config structs).
  nh.param(name, value, value);
}

void get(const ros::NodeHandle& nh, const std::string& name, uint32_t& value) {
  int v = static_cast<int>(value);
  nh.param(name, v, v);
  if (v < 1) throw std::invalid_argument("parameter " + nh.resolveName(name) + " must be >= 1");
  value = static_cast<uint32_t>(v);
}

void positive(const ros::NodeHandle& nh, const std::string& name, double v) {
  if (!(v > 0.0)) throw std::invalid_argument("parameter " + nh.resolveName(name) + " must be > 0");
}

}  // namespace

NodeOptions loadNodeOptions(const ros::NodeHandle& pnh) {
  NodeOptions o;
  if (!pnh.getParam("world_file", o.world_file))
    throw std::invalid_argument("parameter " + pnh.resolveName("world_file") + " is required");
  std::string mode = "lockstep";
  get(pnh, "mode", mode);
  if (mode == "lockstep") {
    o.mode = Mode::kLockstep;
  } else if (mode == "realtime") {
    o.mode = Mode::kRealtime;
  } else {
    throw std::invalid_argument("parameter " + pnh.resolveName("mode") +
                                " must be lockstep or realtime, got '" + mode + "'");
  }
  get(pnh, "seed", o.seed);
  get(pnh, "randomize_start", o.randomize_start);
  get(pnh, "real_time_factor", o.real_time_factor);
  positive(pnh, "real_time_factor", o.real_time_factor);
  get(pnh, "realtime_auto_reset", o.realtime_auto_reset);
  get(pnh, "lockstep_timeout", o.lockstep_timeout);
  positive(pnh, "lockstep_timeout", o.lockstep_timeout);
  get(pnh, "lockstep_timeout_exit", o.lockstep_timeout_exit);
  get(pnh, "wait_for_subscriber", o.wait_for_subscriber);
  get(pnh, "publish_tf", o.publish_tf);
  get(pnh, "map_frame", o.map_frame);
  get(pnh, "odom_frame", o.odom_frame);
  get(pnh, "base_frame", o.base_frame);
  return o;
}

SimConfig loadSimConfig(const ros::NodeHandle& pnh) {
  SimConfig c;
  get(pnh, "control_period", c.control_period);
  positive(pnh, "control_period", c.control_period);
  get(pnh, "substeps", c.substeps);
  if (c.substeps < 1) throw std::invalid_argument("parameter substeps must be >= 1");
  get(pnh, "max_steps", c.max_steps);
  get(pnh, "start_sigma_xy", c.start_sigma_xy);
  get(pnh, "start_sigma_theta", c.start_sigma_theta);

  const ros::NodeHandle r(pnh, "robot");
  get(r, "wheel_radius", c.robot.wheel_radius);
  get(r, "wheel_separation", c.robot.wheel_separation);
  get(r, "length", c.robot.length);
  get(r, "width", c.robot.width);
  get(r, "height", c.robot.height);
  get(r, "mass", c.robot.mass);
  get(r, "max_wheel_speed", c.robot.max_wheel_speed);
  positive(r, "wheel_radius", c.robot.wheel_radius);
  positive(r, "wheel_separation", c.robot.wheel_separation);

  const ros::NodeHandle g(pnh, "gps");
  get(g, "enabled", c.gps.enabled);
  get(g, "rate", c.gps.rate_hz);
  get(g, "sigma_horizontal", c.gps.sigma_horizontal);
  get(g, "sigma_vertical", c.gps.sigma_vertical);
  get(g, "bias_east", c.gps.bias_east);
  get(g, "bias_north", c.gps.bias_north);
  get(g, "dropout", c.gps.dropout);
  get(g, "antenna_height", c.gps.antenna_height);

  // The map origin is shared with the EKF and the learner (config/datum.yaml).
  const ros::NodeHandle d(pnh, "datum");
  get(d, "latitude", c.gps.datum_latitude);
  get(d, "longitude", c.gps.datum_longitude);
  get(d, "altitude", c.gps.datum_altitude);

  const ros::NodeHandle i(pnh, "imu");
  get(i, "enabled", c.imu.enabled);
  get(i, "rate", c.imu.rate_hz);
  get(i, "gyro_sigma", c.imu.gyro_sigma);
  get(i, "gyro_bias_initial", c.imu.gyro_bias_initial);
  get(i, "gyro_bias_walk", c.imu.gyro_bias_walk);
  get(i, "accel_sigma", c.imu.accel_sigma);
  get(i, "dropout", c.imu.dropout);

  const ros::NodeHandle o(pnh, "wheel_odom");
  get(o, "enabled", c.odom.enabled);
  get(o, "rate", c.odom.rate_hz);
  get(o, "slip_sigma", c.odom.slip_sigma);

  const ros::NodeHandle s(pnh, "sonar");
  get(s, "enabled", c.sonar.enabled);
  get(s, "rate", c.sonar.rate_hz);
  get(s, "min_range", c.sonar.min_range);
  get(s, "max_range", c.sonar.max_range);
  get(s, "sigma", c.sonar.sigma);
  get(s, "dropout", c.sonar.dropout);
  get(s, "beam_width_deg", c.sonar.beam_width_deg);
  get(s, "rays_per_sonar", c.sonar.rays_per_sonar);
  get(s, "height", c.sonar.height);

  const ros::NodeHandle k(pnh, "camera");
  get(k, "enabled", c.camera.enabled);
  get(k, "rate", c.camera.rate_hz);
  get(k, "width", c.camera.width);
  get(k, "height", c.camera.height);
  get(k, "hfov_deg", c.camera.hfov_deg);
  get(k, "vfov_deg", c.camera.vfov_deg);
  get(k, "mount_x", c.camera.mount_x);
  get(k, "mount_y", c.camera.mount_y);
  get(k, "mount_z", c.camera.mount_z);
  get(k, "min_depth", c.camera.min_depth);
  get(k, "max_depth", c.camera.max_depth);
  get(k, "depth_noise_scale", c.camera.depth_noise_scale);
  get(k, "hole_probability", c.camera.hole_probability);
  if (c.camera.width < 1 || c.camera.height < 1)
    throw std::invalid_argument("parameter camera/width and camera/height must be >= 1");
  return c;
}

}  // namespace ekf_dqn_sim
