// The core's robot and datum defaults (used by ROS-free tools and tests; simulator_node
// requires robot/* and datum/* from config/) must not drift from config/robot.yaml and
// config/datum.yaml.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "ekf_dqn_sim/simulator.h"
#include "test_helpers.h"

using namespace ekf_dqn_sim;

TEST(SharedFacts, RobotDefaultsAreConfigRobotYaml) {
  const YAML::Node r = YAML::LoadFile(test::worldsDir() + "/../robot.yaml")["robot"];
  const RobotParams p;
  EXPECT_EQ(p.wheel_radius, r["wheel_radius"].as<double>());
  EXPECT_EQ(p.wheel_separation, r["wheel_separation"].as<double>());
  EXPECT_EQ(p.length, r["length"].as<double>());
  EXPECT_EQ(p.width, r["width"].as<double>());
  EXPECT_EQ(p.height, r["height"].as<double>());
  EXPECT_EQ(p.mass, r["mass"].as<double>());
  EXPECT_EQ(p.max_wheel_speed, r["max_wheel_speed"].as<double>());
}

TEST(SharedFacts, DatumDefaultIsConfigDatumYaml) {
  const YAML::Node d = YAML::LoadFile(test::worldsDir() + "/../datum.yaml")["datum"];
  const GpsConfig g;
  EXPECT_EQ(g.datum_latitude, d["latitude"].as<double>());
  EXPECT_EQ(g.datum_longitude, d["longitude"].as<double>());
  EXPECT_EQ(g.datum_altitude, d["altitude"].as<double>());
}
