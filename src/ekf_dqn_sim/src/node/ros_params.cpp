#include "ekf_dqn_sim/ros_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace ekf_dqn_sim {
namespace {

using ekf_dqn_common::StrictParams;

void positive(const StrictParams& p, const std::string& name, double v) {
  if (!(std::isfinite(v) && v > 0.0)) {
    std::ostringstream ss;
    ss << "> 0 (finite), got " << v;
    p.fail(name, ss.str());
  }
}

NodeOptions loadNodeOptions(StrictParams& p);
SimConfig loadSimConfig(StrictParams& p);

}  // namespace

SimParams loadParams(const ros::NodeHandle& pnh) {
  StrictParams p(pnh, "the ekf_dqn_sim README");
  SimParams out{loadNodeOptions(p), loadSimConfig(p)};
  p.rejectUnknown();
  return out;
}

namespace {

NodeOptions loadNodeOptions(StrictParams& p) {
  NodeOptions o;
  if (!p.get("world_file", o.world_file))
    throw std::invalid_argument("parameter " + p.resolve("world_file") + " is required");
  std::string mode = "lockstep";
  p.get("mode", mode);
  if (mode == "lockstep") {
    o.mode = Mode::kLockstep;
  } else if (mode == "realtime") {
    o.mode = Mode::kRealtime;
  } else {
    throw std::invalid_argument("parameter " + p.resolve("mode") +
                                " must be lockstep or realtime, got '" + mode + "'");
  }
  p.get("seed", o.seed);
  p.get("randomize_start", o.randomize_start);
  p.get("real_time_factor", o.real_time_factor);
  positive(p, "real_time_factor", o.real_time_factor);
  p.get("realtime_auto_reset", o.realtime_auto_reset);
  p.get("lockstep_timeout", o.lockstep_timeout);
  positive(p, "lockstep_timeout", o.lockstep_timeout);
  p.get("lockstep_timeout_exit", o.lockstep_timeout_exit);
  p.get("wait_for_subscriber", o.wait_for_subscriber);
  p.get("publish_tf", o.publish_tf);
  p.get("map_frame", o.map_frame);
  p.get("odom_frame", o.odom_frame);
  p.get("base_frame", o.base_frame);
  const std::pair<const char*, const std::string*> frames[] = {
      {"map_frame", &o.map_frame}, {"odom_frame", &o.odom_frame}, {"base_frame", &o.base_frame}};
  for (const auto& [name, frame] : frames) {
    if (frame->empty())
      throw std::invalid_argument("parameter " + p.resolve(name) + " must not be empty");
  }
  return o;
}

SimConfig loadSimConfig(StrictParams& p) {
  SimConfig c;
  p.get("control_period", c.control_period);
  p.get("substeps", c.substeps);
  p.get("max_steps", c.max_steps);
  p.get("start_sigma_xy", c.start_sigma_xy);
  p.get("start_sigma_theta", c.start_sigma_theta);
  p.get("initialpose_noise", c.initialpose_noise);
  p.get("people_yield", c.people_yield);

  // The robot is config/robot.yaml's, shared with the EKF and the learner: no default.
  const std::pair<const char*, double*> robot[] = {
      {"robot/wheel_radius", &c.robot.wheel_radius},
      {"robot/wheel_separation", &c.robot.wheel_separation},
      {"robot/length", &c.robot.length},
      {"robot/width", &c.robot.width},
      {"robot/height", &c.robot.height},
      {"robot/mass", &c.robot.mass},
      {"robot/max_wheel_speed", &c.robot.max_wheel_speed}};
  for (const auto& [name, value] : robot) *value = p.required<double>(name, "config/robot.yaml");

  p.get("gps/enabled", c.gps.enabled);
  p.get("gps/rate", c.gps.rate_hz);
  p.get("gps/sigma_horizontal", c.gps.sigma_horizontal);
  p.get("gps/sigma_vertical", c.gps.sigma_vertical);
  p.get("gps/bias_east", c.gps.bias_east);
  p.get("gps/bias_north", c.gps.bias_north);
  p.get("gps/dropout", c.gps.dropout);
  p.get("gps/antenna_height", c.gps.antenna_height);
  p.get("gps/antenna_x", c.gps.antenna_x);
  p.get("gps/antenna_y", c.gps.antenna_y);

  // The map origin is shared with the EKF and the learner (config/datum.yaml).
  // No default: a silent origin would put the map frame elsewhere than the EKF's.
  c.gps.datum_latitude = p.required<double>("datum/latitude", "config/datum.yaml");
  c.gps.datum_longitude = p.required<double>("datum/longitude", "config/datum.yaml");
  c.gps.datum_altitude = p.required<double>("datum/altitude", "config/datum.yaml");

  p.get("imu/enabled", c.imu.enabled);
  p.get("imu/rate", c.imu.rate_hz);
  p.get("imu/gyro_sigma", c.imu.gyro_sigma);
  p.get("imu/gyro_bias_initial", c.imu.gyro_bias_initial);
  p.get("imu/gyro_bias_walk", c.imu.gyro_bias_walk);
  p.get("imu/accel_sigma", c.imu.accel_sigma);
  p.get("imu/dropout", c.imu.dropout);
  p.get("imu/mount_x", c.imu.mount_x);
  p.get("imu/mount_y", c.imu.mount_y);
  p.get("imu/mount_z", c.imu.mount_z);
  p.get("imu/mount_roll", c.imu.mount_roll);
  p.get("imu/mount_pitch", c.imu.mount_pitch);
  p.get("imu/mount_yaw", c.imu.mount_yaw);

  p.get("wheel_odom/enabled", c.odom.enabled);
  p.get("wheel_odom/rate", c.odom.rate_hz);
  p.get("wheel_odom/slip_sigma", c.odom.slip_sigma);

  p.get("sonar/enabled", c.sonar.enabled);
  p.get("sonar/rate", c.sonar.rate_hz);
  p.get("sonar/min_range", c.sonar.min_range);
  p.get("sonar/max_range", c.sonar.max_range);
  p.get("sonar/sigma", c.sonar.sigma);
  p.get("sonar/dropout", c.sonar.dropout);
  p.get("sonar/beam_width_deg", c.sonar.beam_width_deg);
  p.get("sonar/rays_per_sonar", c.sonar.rays_per_sonar);
  p.get("sonar/height", c.sonar.height);

  p.get("camera/enabled", c.camera.enabled);
  p.get("camera/rate", c.camera.rate_hz);
  p.get("camera/width", c.camera.width);
  p.get("camera/height", c.camera.height);
  p.get("camera/hfov_deg", c.camera.hfov_deg);
  p.get("camera/vfov_deg", c.camera.vfov_deg);
  p.get("camera/mount_x", c.camera.mount_x);
  p.get("camera/mount_y", c.camera.mount_y);
  p.get("camera/mount_z", c.camera.mount_z);
  p.get("camera/min_depth", c.camera.min_depth);
  p.get("camera/max_depth", c.camera.max_depth);
  p.get("camera/depth_noise_scale", c.camera.depth_noise_scale);
  p.get("camera/hole_probability", c.camera.hole_probability);

  // Ranges are checked by the ROS-free core; report the resolved name.
  try {
    validate(c);
  } catch (const ConfigError& e) {
    throw std::invalid_argument("parameter " + p.resolve(e.param()) + " " + e.reason());
  }
  return c;
}

}  // namespace
}  // namespace ekf_dqn_sim
