#include <gtest/gtest.h>

#include <cmath>

#include "ekf_dqn_sim/simulator.h"
#include "test_helpers.h"

using namespace ekf_dqn_sim;

TEST(Kinematics, StraightLineAtCommandedSpeed) {
  Simulator sim(test::openWorld(), SimConfig{});
  for (int i = 0; i < 20; ++i) sim.step({3.0, 3.0});
  const Pose2D p = sim.output().truth;
  EXPECT_NEAR(p.x, 3.0 * 0.0975 * 2.0, 1e-4);  // v = r * w over 2 s
  EXPECT_NEAR(p.y, 0.0, 1e-6);
  EXPECT_NEAR(p.theta, 0.0, 1e-6);
  EXPECT_NEAR(sim.output().truth_twist.v, 0.2925, 1e-4);
}

TEST(Kinematics, TurnRadiusMatchesDifferentialDriveFormula) {
  const RobotParams r;
  for (const WheelSpeeds w : {WheelSpeeds{1.5, 1.0}, WheelSpeeds{1.0, 1.5}}) {
    Simulator sim(test::openWorld(), SimConfig{});
    const double expected = r.wheel_separation / 2.0 * (w.right + w.left) / (w.right - w.left);
    for (int i = 0; i < 100; ++i) sim.step(w);
    const Pose2D p = sim.output().truth;
    // The instantaneous centre is at (0, R) for a start at the origin facing +x.
    const double radius = std::hypot(p.x, p.y - expected);
    EXPECT_NEAR(std::abs(radius), std::abs(expected), 2e-3);
    EXPECT_NEAR(std::abs(expected), 0.8275, 1e-4);
    EXPECT_NEAR(p.theta, r.wheel_radius * (w.right - w.left) / r.wheel_separation * 10.0, 1e-3);
  }
}

TEST(Kinematics, TwistWheelRoundTrip) {
  const RobotParams r;
  const WheelSpeeds w{1.5, 1.0};
  const WheelSpeeds back = twistToWheels(wheelsToTwist(w, r), r);
  EXPECT_NEAR(back.left, 1.5, 1e-12);
  EXPECT_NEAR(back.right, 1.0, 1e-12);
}

TEST(Kinematics, CommandValidation) {
  const RobotParams r;
  std::string why;
  EXPECT_TRUE(Simulator::validCommand({6.0, -6.0}, r, &why));
  EXPECT_FALSE(Simulator::validCommand({6.1, 0.0}, r, &why));
  EXPECT_FALSE(Simulator::validCommand({NAN, 0.0}, r, &why));
  EXPECT_FALSE(Simulator::validCommand({0.0, INFINITY}, r, &why));
}

TEST(Determinism, SameSeedSameTrajectoryAndSensors) {
  auto run = [](uint64_t seed) {
    Simulator sim(test::openWorld(), SimConfig{});
    sim.reset(seed, true);
    std::vector<double> trace;
    for (int i = 0; i < 200; ++i) {
      sim.step(i % 50 < 25 ? WheelSpeeds{1.5, 1.0} : WheelSpeeds{3.0, 3.0});
      const auto& o = sim.output();
      trace.push_back(o.truth.x);
      trace.push_back(o.truth.y);
      if (o.gps) trace.push_back(o.gps->latitude);
      if (o.imu) trace.push_back(o.imu->gyro_z);
      if (o.odom) trace.push_back(o.odom->pose.x);
      if (o.sonar) trace.push_back(o.sonar->range[3]);
    }
    return trace;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(Reset, RandomisedStartStaysInRangeAndExplicitPoseIsChecked) {
  WorldConfig w = test::openWorld();
  w.start.random_xy = 0.5;
  w.start.random_theta = 0.3;
  Simulator sim(w, SimConfig{});
  const ResetResult r = sim.reset(3, true);
  ASSERT_TRUE(r.ok);
  EXPECT_LE(std::abs(r.start.x), 0.5);
  EXPECT_LE(std::abs(r.start.theta), 0.3);
  EXPECT_FALSE(sim.reset(3, false, Pose2D{0.0, -19.9, 0.0}).ok);  // inside the south wall
  EXPECT_TRUE(sim.reset(3, false, Pose2D{2.0, 1.0, 0.5}).ok);
  EXPECT_NEAR(sim.output().truth.x, 2.0, 1e-6);
}
