#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "ekf_dqn_sim/simulator.h"

namespace ekf_dqn_sim {
namespace {

template <typename T>
[[noreturn]] void fail(const std::string& param, const std::string& range, T got) {
  std::ostringstream ss;
  ss << "must be " << range << ", got " << got;
  throw ConfigError(param, ss.str());
}

void finite(const std::string& p, double v) {
  if (!std::isfinite(v)) fail(p, "finite", v);
}

void positive(const std::string& p, double v) {
  if (!(std::isfinite(v) && v > 0.0)) fail(p, "> 0 (finite)", v);
}

void nonNegative(const std::string& p, double v) {
  if (!(std::isfinite(v) && v >= 0.0)) fail(p, ">= 0 (finite)", v);
}

void probability(const std::string& p, double v) {
  if (!(v >= 0.0 && v <= 1.0)) fail(p, "in [0, 1]", v);
}

void atLeastOne(const std::string& p, long long v) {
  if (v < 1) fail(p, ">= 1", v);
}

// A sensor publishes at most once per tick (periodTicks() is at least 1).
void rate(const std::string& p, double hz, double control_period) {
  const double tick_hz = 1.0 / control_period;
  if (!(std::isfinite(hz) && hz > 0.0 && hz <= tick_hz * (1.0 + 1e-9))) {
    std::ostringstream range;
    range << "in (0, " << tick_hz << "] Hz (at most one message per control_period)";
    fail(p, range.str(), hz);
  }
}

void fov(const std::string& p, double deg) {
  if (!(deg > 0.0 && deg < 180.0)) fail(p, "in (0, 180) deg", deg);
}

// 0 <= lo < hi, both finite.
void range(const std::string& lo_name, double lo, const std::string& hi_name, double hi) {
  nonNegative(lo_name, lo);
  finite(hi_name, hi);
  if (!(hi > lo)) {
    std::ostringstream ss;
    ss << "> " << lo_name << " (" << lo << ")";
    fail(hi_name, ss.str(), hi);
  }
}

}  // namespace

void validate(const SimConfig& c) {
  positive("control_period", c.control_period);
  atLeastOne("substeps", c.substeps);
  atLeastOne("max_steps", c.max_steps);
  nonNegative("start_sigma_xy", c.start_sigma_xy);
  nonNegative("start_sigma_theta", c.start_sigma_theta);

  const RobotParams& r = c.robot;
  positive("robot/wheel_radius", r.wheel_radius);
  positive("robot/wheel_separation", r.wheel_separation);
  positive("robot/length", r.length);
  positive("robot/width", r.width);
  positive("robot/height", r.height);
  positive("robot/mass", r.mass);
  positive("robot/max_wheel_speed", r.max_wheel_speed);

  const GpsConfig& g = c.gps;
  rate("gps/rate", g.rate_hz, c.control_period);
  nonNegative("gps/sigma_horizontal", g.sigma_horizontal);
  nonNegative("gps/sigma_vertical", g.sigma_vertical);
  finite("gps/bias_east", g.bias_east);
  finite("gps/bias_north", g.bias_north);
  probability("gps/dropout", g.dropout);
  finite("gps/antenna_height", g.antenna_height);
  finite("gps/antenna_x", g.antenna_x);
  finite("gps/antenna_y", g.antenna_y);
  if (!(g.datum_latitude > -90.0 && g.datum_latitude < 90.0))
    fail("datum/latitude", "in (-90, 90) deg", g.datum_latitude);
  if (!(g.datum_longitude >= -180.0 && g.datum_longitude <= 180.0))
    fail("datum/longitude", "in [-180, 180] deg", g.datum_longitude);
  finite("datum/altitude", g.datum_altitude);

  const ImuConfig& i = c.imu;
  rate("imu/rate", i.rate_hz, c.control_period);
  nonNegative("imu/gyro_sigma", i.gyro_sigma);
  nonNegative("imu/gyro_bias_initial", i.gyro_bias_initial);
  nonNegative("imu/gyro_bias_walk", i.gyro_bias_walk);
  nonNegative("imu/accel_sigma", i.accel_sigma);
  probability("imu/dropout", i.dropout);
  for (const auto& [name, value] : {std::pair<const char*, double>{"imu/mount_x", i.mount_x},
                                    {"imu/mount_y", i.mount_y},
                                    {"imu/mount_z", i.mount_z},
                                    {"imu/mount_roll", i.mount_roll},
                                    {"imu/mount_pitch", i.mount_pitch},
                                    {"imu/mount_yaw", i.mount_yaw}})
    finite(name, value);

  rate("wheel_odom/rate", c.odom.rate_hz, c.control_period);
  nonNegative("wheel_odom/slip_sigma", c.odom.slip_sigma);

  const SonarConfig& s = c.sonar;
  rate("sonar/rate", s.rate_hz, c.control_period);
  range("sonar/min_range", s.min_range, "sonar/max_range", s.max_range);
  nonNegative("sonar/sigma", s.sigma);
  probability("sonar/dropout", s.dropout);
  if (!(s.beam_width_deg >= 0.0 && s.beam_width_deg < 180.0))
    fail("sonar/beam_width_deg", "in [0, 180) deg", s.beam_width_deg);
  if (s.rays_per_sonar < 1 || s.rays_per_sonar > 1000)
    fail("sonar/rays_per_sonar", "in [1, 1000]", s.rays_per_sonar);
  finite("sonar/height", s.height);

  const CameraConfig& k = c.camera;
  rate("camera/rate", k.rate_hz, c.control_period);
  if (k.width < 1 || k.width > 4096) fail("camera/width", "in [1, 4096] pixels", k.width);
  if (k.height < 1 || k.height > 4096) fail("camera/height", "in [1, 4096] pixels", k.height);
  fov("camera/hfov_deg", k.hfov_deg);
  fov("camera/vfov_deg", k.vfov_deg);
  finite("camera/mount_x", k.mount_x);
  finite("camera/mount_y", k.mount_y);
  finite("camera/mount_z", k.mount_z);
  range("camera/min_depth", k.min_depth, "camera/max_depth", k.max_depth);
  nonNegative("camera/depth_noise_scale", k.depth_noise_scale);
  probability("camera/hole_probability", k.hole_probability);
}

}  // namespace ekf_dqn_sim
