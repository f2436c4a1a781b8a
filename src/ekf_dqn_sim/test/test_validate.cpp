#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "ekf_dqn_sim/simulator.h"
#include "test_helpers.h"

using namespace ekf_dqn_sim;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Case {
  std::string param;  // expected ConfigError::param()
  std::string label;  // gtest name suffix
  std::function<void(SimConfig&)> set;
};

std::vector<Case> badCases() {
  std::vector<Case> v;
  auto add = [&](const std::string& p, const std::string& l, std::function<void(SimConfig&)> f) {
    v.push_back({p, l, std::move(f)});
  };
  add("control_period", "zero", [](SimConfig& c) { c.control_period = 0.0; });
  add("control_period", "nan", [](SimConfig& c) { c.control_period = kNaN; });
  add("substeps", "zero", [](SimConfig& c) { c.substeps = 0; });
  add("max_steps", "zero", [](SimConfig& c) { c.max_steps = 0; });
  add("start_sigma_xy", "negative", [](SimConfig& c) { c.start_sigma_xy = -0.1; });
  add("start_sigma_theta", "inf", [](SimConfig& c) { c.start_sigma_theta = kInf; });
  add("robot/wheel_radius", "zero", [](SimConfig& c) { c.robot.wheel_radius = 0.0; });
  add("robot/wheel_separation", "negative", [](SimConfig& c) { c.robot.wheel_separation = -1; });
  add("robot/length", "zero", [](SimConfig& c) { c.robot.length = 0.0; });
  add("robot/width", "nan", [](SimConfig& c) { c.robot.width = kNaN; });
  add("robot/height", "negative", [](SimConfig& c) { c.robot.height = -0.2; });
  add("robot/mass", "zero", [](SimConfig& c) { c.robot.mass = 0.0; });
  add("robot/max_wheel_speed", "zero", [](SimConfig& c) { c.robot.max_wheel_speed = 0.0; });
  add("gps/rate", "zero", [](SimConfig& c) { c.gps.rate_hz = 0.0; });
  add("gps/rate", "above_tick_rate", [](SimConfig& c) { c.gps.rate_hz = 20.0; });
  add("gps/sigma_horizontal", "negative", [](SimConfig& c) { c.gps.sigma_horizontal = -0.25; });
  add("gps/sigma_vertical", "nan", [](SimConfig& c) { c.gps.sigma_vertical = kNaN; });
  add("gps/bias_east", "inf", [](SimConfig& c) { c.gps.bias_east = kInf; });
  add("gps/bias_north", "nan", [](SimConfig& c) { c.gps.bias_north = kNaN; });
  add("gps/dropout", "above_one", [](SimConfig& c) { c.gps.dropout = 1.5; });
  add("gps/dropout", "negative", [](SimConfig& c) { c.gps.dropout = -0.1; });
  add("gps/antenna_height", "nan", [](SimConfig& c) { c.gps.antenna_height = kNaN; });
  add("datum/latitude", "pole", [](SimConfig& c) { c.gps.datum_latitude = 90.0; });
  add("datum/longitude", "beyond", [](SimConfig& c) { c.gps.datum_longitude = 181.0; });
  add("datum/altitude", "nan", [](SimConfig& c) { c.gps.datum_altitude = kNaN; });
  add("imu/rate", "negative", [](SimConfig& c) { c.imu.rate_hz = -10.0; });
  add("imu/gyro_sigma", "negative", [](SimConfig& c) { c.imu.gyro_sigma = -0.01; });
  add("imu/gyro_bias_initial", "negative", [](SimConfig& c) { c.imu.gyro_bias_initial = -1; });
  add("imu/gyro_bias_walk", "nan", [](SimConfig& c) { c.imu.gyro_bias_walk = kNaN; });
  add("imu/accel_sigma", "negative", [](SimConfig& c) { c.imu.accel_sigma = -0.05; });
  add("imu/dropout", "nan", [](SimConfig& c) { c.imu.dropout = kNaN; });
  add("wheel_odom/rate", "inf", [](SimConfig& c) { c.odom.rate_hz = kInf; });
  add("wheel_odom/slip_sigma", "negative", [](SimConfig& c) { c.odom.slip_sigma = -0.02; });
  add("sonar/rate", "zero", [](SimConfig& c) { c.sonar.rate_hz = 0.0; });
  add("sonar/min_range", "negative", [](SimConfig& c) { c.sonar.min_range = -0.1; });
  add("sonar/max_range", "equal_min", [](SimConfig& c) { c.sonar.max_range = c.sonar.min_range; });
  add("sonar/max_range", "below_min", [](SimConfig& c) { c.sonar.max_range = 0.1; });
  add("sonar/sigma", "negative", [](SimConfig& c) { c.sonar.sigma = -0.01; });
  add("sonar/dropout", "above_one", [](SimConfig& c) { c.sonar.dropout = 2.0; });
  add("sonar/beam_width_deg", "negative", [](SimConfig& c) { c.sonar.beam_width_deg = -15.0; });
  add("sonar/beam_width_deg", "half_turn", [](SimConfig& c) { c.sonar.beam_width_deg = 180.0; });
  add("sonar/rays_per_sonar", "zero", [](SimConfig& c) { c.sonar.rays_per_sonar = 0; });
  add("sonar/height", "nan", [](SimConfig& c) { c.sonar.height = kNaN; });
  add("camera/rate", "above_tick_rate", [](SimConfig& c) { c.camera.rate_hz = 30.0; });
  add("camera/width", "zero", [](SimConfig& c) { c.camera.width = 0; });
  add("camera/width", "huge", [](SimConfig& c) { c.camera.width = 100000; });
  add("camera/height", "negative", [](SimConfig& c) { c.camera.height = -60; });
  add("camera/hfov_deg", "zero", [](SimConfig& c) { c.camera.hfov_deg = 0.0; });
  add("camera/hfov_deg", "half_turn", [](SimConfig& c) { c.camera.hfov_deg = 180.0; });
  add("camera/vfov_deg", "nan", [](SimConfig& c) { c.camera.vfov_deg = kNaN; });
  add("camera/mount_x", "inf", [](SimConfig& c) { c.camera.mount_x = kInf; });
  add("camera/mount_y", "nan", [](SimConfig& c) { c.camera.mount_y = kNaN; });
  add("camera/mount_z", "inf", [](SimConfig& c) { c.camera.mount_z = -kInf; });
  add("camera/min_depth", "negative", [](SimConfig& c) { c.camera.min_depth = -0.5; });
  add("camera/max_depth", "below_min", [](SimConfig& c) { c.camera.max_depth = 0.4; });
  add("camera/depth_noise_scale", "negative",
      [](SimConfig& c) { c.camera.depth_noise_scale = -1; });
  add("camera/hole_probability", "above_one",
      [](SimConfig& c) { c.camera.hole_probability = 1.01; });
  return v;
}

class ValidateRejects : public testing::TestWithParam<Case> {};

TEST_P(ValidateRejects, NamesTheParameter) {
  SimConfig c;
  GetParam().set(c);
  try {
    validate(c);
    FAIL() << "accepted a bad " << GetParam().param;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.param(), GetParam().param) << e.what();
    const std::string msg = e.what();
    EXPECT_EQ(msg.find(GetParam().param), 0u) << msg;
    EXPECT_NE(msg.find("must be"), std::string::npos) << msg;
  }
}

std::string caseName(const testing::TestParamInfo<Case>& info) {
  std::string n = info.param.param + "_" + info.param.label;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(EveryRule, ValidateRejects, testing::ValuesIn(badCases()), caseName);

TEST(Validate, DefaultsAndBoundariesAreAccepted) {
  EXPECT_NO_THROW(validate(SimConfig{}));
  SimConfig c;
  c.start_sigma_xy = c.start_sigma_theta = 0.0;
  c.gps.sigma_horizontal = c.gps.sigma_vertical = 0.0;
  c.gps.dropout = 1.0;
  c.imu.dropout = 0.0;
  c.imu.gyro_sigma = c.imu.accel_sigma = c.imu.gyro_bias_initial = c.imu.gyro_bias_walk = 0.0;
  c.odom.slip_sigma = 0.0;
  c.sonar.sigma = 0.0;
  c.sonar.dropout = 1.0;
  c.sonar.min_range = 0.0;
  c.sonar.beam_width_deg = 0.0;
  c.camera.hole_probability = 1.0;
  c.camera.depth_noise_scale = 0.0;
  c.camera.width = c.camera.height = 1;
  c.camera.hfov_deg = c.camera.vfov_deg = 179.0;
  c.gps.rate_hz = 0.01;
  c.imu.rate_hz = 10.0;  // exactly one per tick at control_period 0.1
  c.gps.bias_east = -3.0;
  c.gps.datum_latitude = -89.0;
  c.gps.datum_longitude = -180.0;
  EXPECT_NO_THROW(validate(c));
  c.control_period = 0.05;
  c.camera.rate_hz = 20.0;
  EXPECT_NO_THROW(validate(c));
}

TEST(Validate, SimulatorConstructorValidates) {
  SimConfig c;
  c.sonar.dropout = 1.5;
  EXPECT_THROW(Simulator(test::openWorld(), c), ConfigError);
}

}  // namespace
