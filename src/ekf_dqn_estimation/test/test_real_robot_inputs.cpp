// Inputs from other robots: command freshness, drive limits, clock guard, sensor mounts,
// GPS antenna offset, per-sensor masks, datum from the first fix.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "ekf_dqn_estimation/command_limits.h"
#include "ekf_dqn_estimation/ekf_core.h"
#include "ekf_dqn_estimation/geo_datum.h"
#include "ekf_dqn_estimation/sensor_mount.h"
#include "ekf_dqn_estimation/time_guard.h"

namespace ekf = ekf_dqn_estimation;
using ekf::Status;

namespace {

constexpr ekf::Stamp kT0 = 1000000000;   // 1 s
constexpr ekf::Stamp kTick = 100000000;  // 0.1 s
constexpr double kPi = 3.14159265358979323846;

ekf::EkfCore movingFilter(ekf::CommandUse use, double yaw = 0.0) {
  ekf::EkfConfig c;
  c.command.use = use;
  c.command.timeout = 0.5;
  ekf::EkfCore f(c);
  mrpt::poses::CPosePDFGaussian pose;
  pose.mean = mrpt::poses::CPose2D(0.0, 0.0, yaw);
  pose.cov.setIdentity();
  pose.cov *= 1e-4;
  EXPECT_EQ(f.reset(kT0, pose, Eigen::Vector2d(0.3, 0.0)), Status::kAccepted);
  return f;
}

Eigen::Quaterniond rpy(double roll, double pitch, double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

}  // namespace

TEST(CommandUse, WithoutCommandsTheModelIsConstantVelocity) {
  ekf::EkfCore fresh = movingFilter(ekf::CommandUse::kWhileFresh);
  ekf::EkfCore never = movingFilter(ekf::CommandUse::kNever);
  ekf::EkfCore always = movingFilter(ekf::CommandUse::kAlways);
  for (ekf::EkfCore* f : {&fresh, &never, &always}) {
    ASSERT_EQ(f->predictTo(kT0 + 10 * kTick), Status::kAccepted);
  }
  EXPECT_NEAR(fresh.state()(ekf::kV), 0.3, 1e-12);
  EXPECT_NEAR(fresh.state()(ekf::kX), 0.3, 1e-9);
  EXPECT_NEAR(never.state()(ekf::kX), 0.3, 1e-9);
  // `true`: a zero command until the first one arrives (the old behaviour).
  EXPECT_EQ(always.state()(ekf::kV), 0.0);
  EXPECT_EQ(always.state()(ekf::kX), 0.0);
}

TEST(CommandUse, FreshCommandDrivesUntilItsTimeout) {
  ekf::EkfCore f = movingFilter(ekf::CommandUse::kWhileFresh);
  f.setCommand({0.5, 0.0}, kT0);
  EXPECT_TRUE(f.commandActive(kT0 + 5 * kTick));
  EXPECT_FALSE(f.commandActive(kT0 + 6 * kTick));
  ASSERT_EQ(f.predictTo(kT0 + 2 * kTick), Status::kAccepted);
  EXPECT_NEAR(f.state()(ekf::kV), 0.5, 1e-12);
  // Stale after 0.5 s: the velocity it left is held, not forced to the command or to 0.
  ASSERT_EQ(f.predictTo(kT0 + 20 * kTick), Status::kAccepted);
  EXPECT_NEAR(f.state()(ekf::kV), 0.5, 1e-12);
  EXPECT_NEAR(f.state()(ekf::kX), 1.0, 1e-9);
  EXPECT_FALSE(f.commandActive(f.stamp()));
}

TEST(CommandUse, ResetForgetsTheCommand) {
  ekf::EkfCore f = movingFilter(ekf::CommandUse::kWhileFresh);
  f.setCommand({0.5, 0.2});
  f.reset(kT0 + kTick);
  EXPECT_FALSE(f.commandActive(kT0 + kTick));
}

TEST(DriveLimits, WheelSpeedsBeyondTheRobotsAreRejected) {
  ekf::DriveLimits p3dx{0.0975, 0.331, 6.0};
  EXPECT_NEAR(p3dx.maxSpeed(), 0.585, 1e-12);
  EXPECT_FALSE(ekf::commandViolation({0.2925, 0.0}, p3dx));  // the paper's (3, 3) rad/s
  EXPECT_FALSE(ekf::commandViolation({0.585, 0.0}, p3dx));   // exactly at the limit
  EXPECT_FALSE(ekf::commandViolation({0.0, p3dx.maxYawRate()}, p3dx));
  const auto fast = ekf::commandViolation({1e6, 0.0}, p3dx);
  ASSERT_TRUE(fast);
  EXPECT_NE(fast->find("beyond"), std::string::npos);
  EXPECT_TRUE(ekf::commandViolation({0.3, 3.7}, p3dx));  // spinning too fast
  EXPECT_TRUE(ekf::commandViolation({std::nan(""), 0.0}, p3dx));
  // Unknown limits: only non-finite commands are rejected.
  EXPECT_FALSE(ekf::commandViolation({1e6, 0.0}, ekf::DriveLimits()));
  EXPECT_TRUE(
      ekf::commandViolation({std::numeric_limits<double>::infinity(), 0.0}, ekf::DriveLimits()));
}

TEST(TimeGuard, FutureStampsAndClockJumps) {
  ekf::TimeGuard g(1.0, 0.5);
  EXPECT_FALSE(g.future(kT0 + 1000 * 10 * kTick));  // clock unknown: nothing judged
  EXPECT_FALSE(g.clockJumpedBack(0));
  EXPECT_FALSE(g.clockJumpedBack(100 * kT0));
  EXPECT_FALSE(g.future(100 * kT0 + 10 * kTick));  // 1 s ahead: within the tolerance
  EXPECT_TRUE(g.future(100 * kT0 + 11 * kTick));
  EXPECT_TRUE(g.future(1100 * kT0));                       // the 1000 s GPS fix
  EXPECT_FALSE(g.clockJumpedBack(100 * kT0 - 4 * kTick));  // small step back, tolerated
  EXPECT_FALSE(g.clockJumpedBack(100 * kT0 - 4 * kTick));
  EXPECT_TRUE(g.clockJumpedBack(60 * kT0));  // bag loop
  EXPECT_NEAR(g.lastJumpSeconds(), 40.0, 1e-9);
  EXPECT_FALSE(g.clockJumpedBack(60 * kT0 + kTick));
}

TEST(SensorMount, SidewaysImuReadsAsBaseLink) {
  ekf::SensorMount m;
  m.rotation = rpy(kPi / 2, 0.0, kPi / 2);
  const Eigen::Matrix3d R = m.rotation.toRotationMatrix();
  ekf::ImuReading in;
  const double yaw_rate = 0.3, base_yaw = 0.7;
  in.angular_velocity = R.transpose() * Eigen::Vector3d(0.0, 0.0, yaw_rate);
  in.linear_acceleration = R.transpose() * Eigen::Vector3d(0.1, 0.0, 9.81);
  in.orientation = rpy(0.0, 0.0, base_yaw) * m.rotation;  // world <- imu
  in.angular_velocity_covariance = Eigen::Vector3d(1e-4, 2e-4, 3e-4).asDiagonal();
  const ekf::ImuReading b = ekf::imuInBase(in, m);
  EXPECT_LT((b.angular_velocity - Eigen::Vector3d(0.0, 0.0, yaw_rate)).norm(), 1e-12);
  EXPECT_LT((b.linear_acceleration - Eigen::Vector3d(0.1, 0.0, 9.81)).norm(), 1e-12);
  EXPECT_NEAR(b.orientation.toRotationMatrix().eulerAngles(2, 1, 0)(0), base_yaw, 1e-9);
  // The base's z axis is the sensor's y axis here: its variance goes with it.
  EXPECT_NEAR(b.angular_velocity_covariance(2, 2), 2e-4, 1e-15);
  // The identity mount leaves the data bit-identical.
  const ekf::ImuReading same = ekf::imuInBase(in, ekf::SensorMount());
  EXPECT_EQ(same.angular_velocity, in.angular_velocity);
}

TEST(SensorMount, OdometryOfAnotherFrameMovesToBaseLink) {
  ekf::SensorMount child;  // 0.2 m ahead, facing backwards
  child.rotation = rpy(0.0, 0.0, kPi);
  child.translation << 0.2, 0.0, 0.0;
  ekf::Vector6d twist;
  twist << -0.5, 0.0, 0.0, 0.0, 0.0, 0.1;
  ekf::Vector6d b;
  ekf::Matrix6d cov;
  ekf::twistInBase(twist, ekf::Matrix6d::Identity() * 1e-4, child, &b, &cov);
  EXPECT_NEAR(b(0), 0.5, 1e-12);
  EXPECT_NEAR(b(1), -0.02, 1e-12);  // the base origin swings around the frame
  EXPECT_NEAR(b(5), 0.1, 1e-12);
  EXPECT_NEAR(cov(0, 0), 1e-4 + 0.0, 1e-15);
}

TEST(GpsAntenna, FixOfAnOffsetAntennaKeepsTheBaseInPlace) {
  ekf::EkfCore f = movingFilter(ekf::CommandUse::kNever, kPi / 2);
  ekf::GpsMeasurement m;
  m.stamp = kT0;
  m.covariance = 0.01 * Eigen::Matrix2d::Identity();
  m.antenna << 0.5, 0.0;   // 0.5 m ahead of base_link, which faces north
  m.position << 0.0, 0.5;  // exactly where that antenna is
  ASSERT_EQ(f.update(m), Status::kAccepted);
  EXPECT_NEAR(f.state()(ekf::kX), 0.0, 1e-9);
  EXPECT_NEAR(f.state()(ekf::kY), 0.0, 1e-9);
  // First fix after a reset: the base is put behind the antenna along the yaw.
  ekf::EkfConfig c;
  c.initial_pose << 0.0, 0.0, kPi / 2;
  c.initial_sigma << 10.0, 10.0, 0.01;
  ekf::EkfCore g(c);
  g.reset(kT0);
  m.position << 3.0, 4.5;
  ASSERT_EQ(g.update(m), Status::kInitialized);
  EXPECT_NEAR(g.state()(ekf::kX), 3.0, 1e-9);
  EXPECT_NEAR(g.state()(ekf::kY), 4.0, 1e-9);
  EXPECT_GT(g.covariance()(ekf::kX, ekf::kX), 0.01);  // the yaw's share of the lever arm
}

TEST(FuseMask, SingleComponentsUpdateOnlyTheirState) {
  ekf::EkfCore f = movingFilter(ekf::CommandUse::kNever);
  ekf::ImuMeasurement yaw_only;
  yaw_only.stamp = kT0 + kTick;
  yaw_only.has_yaw = true;
  yaw_only.yaw = 0.01;
  yaw_only.yaw_variance = 1e-4;
  yaw_only.has_yaw_rate = false;
  yaw_only.yaw_rate = std::nan("");  // not selected: never looked at
  ASSERT_EQ(f.update(yaw_only), Status::kAccepted);
  EXPECT_GT(f.state()(ekf::kYaw), 0.0);
  ekf::OdomTwistMeasurement v_only;
  v_only.stamp = kT0 + 2 * kTick;
  v_only.twist << 0.35, 5.0;  // omega not selected: a gyro-less odometry's junk
  v_only.covariance = 1e-4 * Eigen::Matrix2d::Identity();
  v_only.use_omega = false;
  const double omega = f.state()(ekf::kOmega);
  ASSERT_EQ(f.update(v_only), Status::kAccepted);
  EXPECT_GT(f.state()(ekf::kV), 0.3);
  EXPECT_NEAR(f.state()(ekf::kOmega), omega, 0.05);
}

TEST(MapDatum, AutoTakesTheFirstValidFix) {
  ekf::MapDatum d;
  EXPECT_FALSE(d.known());
  EXPECT_FALSE(d.adopt(std::nan(""), 151.2, 20.0));
  EXPECT_FALSE(d.adopt(95.0, 151.2, 20.0));
  EXPECT_TRUE(d.adopt(-33.9, 151.2, 20.0));
  EXPECT_FALSE(d.adopt(-33.8, 151.3, 20.0));
  EXPECT_EQ(d.get().latitude, -33.9);
  const Eigen::Vector3d enu = ekf::geodeticToEnu(d.get(), -33.9, 151.2, 20.0);
  EXPECT_LT(enu.norm(), 1e-6);
  ekf::MapDatum fixed(ekf::GeoDatum{40.4168, -3.7038, 650.0});
  EXPECT_FALSE(fixed.adopt(-33.9, 151.2, 20.0));
  EXPECT_EQ(fixed.get().latitude, 40.4168);
  EXPECT_FALSE(fixed.set(ekf::GeoDatum{0.0, 200.0, 0.0}));
}
