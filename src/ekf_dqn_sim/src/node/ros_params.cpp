#include "ekf_dqn_sim/ros_params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace ekf_dqn_sim {
namespace {

const char* typeName(const XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return "a bool";
    case XmlRpc::XmlRpcValue::TypeInt:
      return "an int";
    case XmlRpc::XmlRpcValue::TypeDouble:
      return "a double";
    case XmlRpc::XmlRpcValue::TypeString:
      return "a string";
    case XmlRpc::XmlRpcValue::TypeArray:
      return "a list";
    case XmlRpc::XmlRpcValue::TypeStruct:
      return "a dictionary";
    default:
      return "an unsupported type";
  }
}

// The raw value of a parameter that is set; false when it is absent, so the
// core's default stays (the defaults live in one place, the config structs).
bool raw(const ros::NodeHandle& nh, const std::string& name, XmlRpc::XmlRpcValue& v) {
  return nh.hasParam(name) && nh.getParam(name, v);
}

[[noreturn]] void wrongType(const ros::NodeHandle& nh, const std::string& name,
                            const std::string& expected, const XmlRpc::XmlRpcValue& v) {
  std::ostringstream ss;
  ss << "parameter " << nh.resolveName(name) << " must be " << expected << ", got " << typeName(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString) {
    ss << " (\"" << static_cast<const std::string&>(v) << "\")";
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    std::ostringstream d;
    d << static_cast<double>(XmlRpc::XmlRpcValue(v));
    const std::string text = d.str();  // 5.0 shows as "5.0", not as the int-looking "5"
    ss << " (" << text << (text.find_first_of(".eEn") == std::string::npos ? ".0" : "") << ")";
  } else if (v.getType() != XmlRpc::XmlRpcValue::TypeArray &&
             v.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    ss << " (" << v << ")";
  }
  throw std::invalid_argument(ss.str());
}

// Strict getters: roscpp's param()/getParam() would silently keep the default
// on a type mismatch, or round a double into an int.
void get(const ros::NodeHandle& nh, const std::string& name, double& value) {
  XmlRpc::XmlRpcValue v;
  if (!raw(nh, name, v)) return;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    value = static_cast<double>(v);
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    value = static_cast<int>(v);
  else
    wrongType(nh, name, "a number (double)", v);
}

void get(const ros::NodeHandle& nh, const std::string& name, int& value) {
  XmlRpc::XmlRpcValue v;
  if (!raw(nh, name, v)) return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt) wrongType(nh, name, "an integer", v);
  value = static_cast<int>(v);
}

void get(const ros::NodeHandle& nh, const std::string& name, uint32_t& value) {
  XmlRpc::XmlRpcValue v;
  if (!raw(nh, name, v)) return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt) wrongType(nh, name, "an integer", v);
  const int i = static_cast<int>(v);
  // The range (>= 1) is validate()'s; a negative value must not wrap around first.
  if (i < 0)
    throw std::invalid_argument("parameter " + nh.resolveName(name) + " must be >= 1, got " +
                                std::to_string(i));
  value = static_cast<uint32_t>(i);
}

void get(const ros::NodeHandle& nh, const std::string& name, bool& value) {
  XmlRpc::XmlRpcValue v;
  if (!raw(nh, name, v)) return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean) wrongType(nh, name, "a bool", v);
  value = static_cast<bool>(v);
}

void get(const ros::NodeHandle& nh, const std::string& name, std::string& value) {
  XmlRpc::XmlRpcValue v;
  if (!raw(nh, name, v)) return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString) wrongType(nh, name, "a string", v);
  value = static_cast<std::string>(v);
}

void positive(const ros::NodeHandle& nh, const std::string& name, double v) {
  if (!(std::isfinite(v) && v > 0.0)) {
    std::ostringstream ss;
    ss << "parameter " << nh.resolveName(name) << " must be > 0 (finite), got " << v;
    throw std::invalid_argument(ss.str());
  }
}

}  // namespace

NodeOptions loadNodeOptions(const ros::NodeHandle& pnh) {
  NodeOptions o;
  if (!pnh.hasParam("world_file"))
    throw std::invalid_argument("parameter " + pnh.resolveName("world_file") + " is required");
  get(pnh, "world_file", o.world_file);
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
  const std::pair<const char*, const std::string*> frames[] = {
      {"map_frame", &o.map_frame}, {"odom_frame", &o.odom_frame}, {"base_frame", &o.base_frame}};
  for (const auto& [name, frame] : frames) {
    if (frame->empty())
      throw std::invalid_argument("parameter " + pnh.resolveName(name) + " must not be empty");
  }
  return o;
}

SimConfig loadSimConfig(const ros::NodeHandle& pnh) {
  SimConfig c;
  get(pnh, "control_period", c.control_period);
  get(pnh, "substeps", c.substeps);
  get(pnh, "max_steps", c.max_steps);
  get(pnh, "start_sigma_xy", c.start_sigma_xy);
  get(pnh, "start_sigma_theta", c.start_sigma_theta);
  get(pnh, "initialpose_noise", c.initialpose_noise);
  get(pnh, "people_yield", c.people_yield);

  const ros::NodeHandle r(pnh, "robot");
  get(r, "wheel_radius", c.robot.wheel_radius);
  get(r, "wheel_separation", c.robot.wheel_separation);
  get(r, "length", c.robot.length);
  get(r, "width", c.robot.width);
  get(r, "height", c.robot.height);
  get(r, "mass", c.robot.mass);
  get(r, "max_wheel_speed", c.robot.max_wheel_speed);

  const ros::NodeHandle g(pnh, "gps");
  get(g, "enabled", c.gps.enabled);
  get(g, "rate", c.gps.rate_hz);
  get(g, "sigma_horizontal", c.gps.sigma_horizontal);
  get(g, "sigma_vertical", c.gps.sigma_vertical);
  get(g, "bias_east", c.gps.bias_east);
  get(g, "bias_north", c.gps.bias_north);
  get(g, "dropout", c.gps.dropout);
  get(g, "antenna_height", c.gps.antenna_height);
  get(g, "antenna_x", c.gps.antenna_x);
  get(g, "antenna_y", c.gps.antenna_y);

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
  get(i, "mount_x", c.imu.mount_x);
  get(i, "mount_y", c.imu.mount_y);
  get(i, "mount_z", c.imu.mount_z);
  get(i, "mount_roll", c.imu.mount_roll);
  get(i, "mount_pitch", c.imu.mount_pitch);
  get(i, "mount_yaw", c.imu.mount_yaw);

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

  // Ranges are checked by the ROS-free core; report the resolved name.
  try {
    validate(c);
  } catch (const ConfigError& e) {
    throw std::invalid_argument("parameter " + pnh.resolveName(e.param()) + " " + e.reason());
  }
  return c;
}

}  // namespace ekf_dqn_sim
