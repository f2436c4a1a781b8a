#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "ekf_dqn_estimation/ekf_core.h"

namespace ekf = ekf_dqn_estimation;
using ekf::Status;

namespace {

constexpr ekf::Stamp kT0 = 1000000000;   // 1 s
constexpr ekf::Stamp kTick = 100000000;  // 0.1 s

ekf::EkfCore startedFilter() {
  ekf::EkfCore f;
  mrpt::poses::CPosePDFGaussian pose;
  pose.mean = mrpt::poses::CPose2D(1.0, 2.0, 0.5);
  pose.cov.setDiagonal(std::vector<double>{0.01, 0.01, 0.001});
  EXPECT_EQ(f.reset(kT0, pose), Status::kAccepted);
  return f;
}

ekf::GpsMeasurement fix(ekf::Stamp t, double x, double y, double sigma = 0.25) {
  ekf::GpsMeasurement m;
  m.stamp = t;
  m.position << x, y;
  m.covariance = sigma * sigma * Eigen::Matrix2d::Identity();
  return m;
}

void expectSameFilter(const ekf::EkfCore& a, const ekf::EkfCore& b) {
  EXPECT_EQ(a.stamp(), b.stamp());
  EXPECT_EQ(a.state(), b.state());
  EXPECT_EQ(a.covariance(), b.covariance());
}

void expectHealthy(const ekf::EkfCore& f) {
  const ekf::StateMatrix P = f.covariance();
  ASSERT_TRUE(f.state().allFinite());
  ASSERT_TRUE(P.allFinite());
  EXPECT_EQ(P, P.transpose());
  EXPECT_EQ(Eigen::LLT<ekf::StateMatrix>(P).info(), Eigen::Success);
}

}  // namespace

TEST(EkfCore, ResetToPoseSetsStateAndRejectsBadPoses) {
  ekf::EkfCore f = startedFilter();
  EXPECT_EQ(f.stamp(), kT0);
  EXPECT_DOUBLE_EQ(f.state()(0), 1.0);
  EXPECT_DOUBLE_EQ(f.state()(2), 0.5);
  EXPECT_FALSE(f.awaitingFirstFix());
  const ekf::EkfCore before = f;

  mrpt::poses::CPosePDFGaussian bad;
  bad.mean = mrpt::poses::CPose2D(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_EQ(f.reset(kT0 + kTick, bad), Status::kRejectedNonFinite);
  bad.mean = mrpt::poses::CPose2D(0, 0, 0);
  bad.cov.setDiagonal(std::vector<double>{-1.0, 1.0, 1.0});
  EXPECT_EQ(f.reset(kT0 + kTick, bad), Status::kRejectedBadCovariance);
  expectSameFilter(f, before);
}

TEST(EkfCore, ResetWithoutPoseTakesTheFirstFix) {
  ekf::EkfCore f = startedFilter();
  f.reset(kT0);
  EXPECT_TRUE(f.awaitingFirstFix());
  EXPECT_EQ(f.update(fix(kT0 + kTick, 40.0, -30.0)), Status::kInitialized);
  EXPECT_FALSE(f.awaitingFirstFix());
  EXPECT_DOUBLE_EQ(f.state()(0), 40.0);
  EXPECT_DOUBLE_EQ(f.state()(1), -30.0);
  EXPECT_NEAR(f.covariance()(0, 0), 0.0625, 1e-12);
  expectHealthy(f);
}

TEST(EkfCore, NonFiniteInputIsRejectedAndStateUnchanged) {
  ekf::EkfCore f = startedFilter();
  const ekf::EkfCore before = f;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  EXPECT_EQ(f.update(fix(kT0 + kTick, nan, 2.0)), Status::kRejectedNonFinite);
  ekf::GpsMeasurement g = fix(kT0 + kTick, 1.0, 2.0);
  g.covariance(1, 1) = inf;
  EXPECT_EQ(f.update(g), Status::kRejectedNonFinite);
  g.covariance(1, 1) = -0.1;
  EXPECT_EQ(f.update(g), Status::kRejectedBadCovariance);

  ekf::ImuMeasurement imu;
  imu.stamp = kT0 + kTick;
  imu.yaw_rate = nan;
  EXPECT_EQ(f.update(imu), Status::kRejectedNonFinite);
  imu.yaw_rate = 0.0;
  imu.has_yaw = true;
  imu.yaw = inf;
  EXPECT_EQ(f.update(imu), Status::kRejectedNonFinite);

  ekf::OdomTwistMeasurement odom;
  odom.stamp = kT0 + kTick;
  odom.twist << 0.1, nan;
  EXPECT_EQ(f.update(odom), Status::kRejectedNonFinite);
  expectSameFilter(f, before);
}

TEST(EkfCore, StaleStampIsRejected) {
  ekf::EkfCore f = startedFilter();
  ASSERT_EQ(f.predictTo(kT0 + 2 * kTick), Status::kAccepted);
  const ekf::EkfCore before = f;
  EXPECT_EQ(f.update(fix(kT0 + kTick, 1.0, 2.0)), Status::kRejectedStale);
  EXPECT_EQ(f.predictTo(kT0), Status::kRejectedStale);
  expectSameFilter(f, before);
  // The same stamp is not stale: several sensors share a tick.
  EXPECT_EQ(f.update(fix(kT0 + 2 * kTick, 1.0, 2.0)), Status::kAccepted);
}

TEST(EkfCore, NumericallyRejectedPredictionKeepsTheFilterTime) {
  ekf::EkfCore f = startedFilter();
  ekf::EkfCore reference = startedFilter();
  const ekf::EkfCore before = f;
  f.setCommand({std::numeric_limits<double>::infinity(), 0.0});
  EXPECT_EQ(f.predictTo(kT0 + kTick), Status::kRejectedNumerical);
  expectSameFilter(f, before);  // time included: the interval is not lost
  // The next prediction covers the whole interval, as if the bad one never happened.
  f.setCommand({0.3, 0.1});
  reference.setCommand({0.3, 0.1});
  EXPECT_EQ(f.predictTo(kT0 + kTick), Status::kAccepted);
  EXPECT_EQ(reference.predictTo(kT0 + kTick), Status::kAccepted);
  expectSameFilter(f, reference);
  EXPECT_GT(f.state()(0), 1.0);
}

TEST(EkfCore, GyroAloneIsGatedWithTheOneDofThreshold) {
  // After a reset the omega variance is initial_twist_sigma^2 = 0.25; with a gyro
  // variance of 0.75, S = 1 and d^2 = innovation^2 = 12: inside the 2-dof gate (13.82),
  // outside the 1-dof one (10.83) that a yaw-rate-only update must use.
  const ekf::EkfConfig defaults;
  EXPECT_DOUBLE_EQ(defaults.imu_rate_gate, 10.83);
  ekf::ImuMeasurement m;
  m.stamp = kT0;
  m.yaw_rate = std::sqrt(12.0);
  m.yaw_rate_variance = 0.75;
  ekf::EkfCore f = startedFilter();
  const ekf::EkfCore before = f;
  EXPECT_EQ(f.update(m), Status::kRejectedOutlier);
  expectSameFilter(f, before);
  m.yaw_rate = std::sqrt(10.0);
  EXPECT_EQ(f.update(m), Status::kAccepted);

  // With yaw as well (2 dof) the 2-dof gate applies: d^2 = 12 + 0 passes.
  ekf::EkfCore g = startedFilter();
  m.yaw_rate = std::sqrt(12.0);
  m.has_yaw = true;
  m.yaw = 0.5;  // the filter's yaw: zero innovation
  m.yaw_variance = 0.01;
  EXPECT_EQ(g.update(m), Status::kAccepted);

  ekf::EkfConfig c;
  c.imu_rate_gate = 13.82;
  ekf::EkfCore h(c);
  mrpt::poses::CPosePDFGaussian pose;
  pose.mean = mrpt::poses::CPose2D(1.0, 2.0, 0.5);
  pose.cov.setDiagonal(std::vector<double>{0.01, 0.01, 0.001});
  ASSERT_EQ(h.reset(kT0, pose), Status::kAccepted);
  m.has_yaw = false;
  EXPECT_EQ(h.update(m), Status::kAccepted);  // the gate is configurable
}

TEST(EkfCore, GatingRejectsOutliersAndKeepsTheEstimate) {
  ekf::EkfCore f = startedFilter();
  const ekf::EkfCore before = f;
  EXPECT_EQ(f.update(fix(kT0, 21.0, 2.0)), Status::kRejectedOutlier);  // 20 m jump
  expectSameFilter(f, before);

  ekf::ImuMeasurement spike;
  spike.stamp = kT0;
  spike.yaw_rate = 5.0;
  spike.yaw_rate_variance = 1e-4;
  EXPECT_EQ(f.update(spike), Status::kRejectedOutlier);
  expectSameFilter(f, before);

  EXPECT_EQ(f.update(fix(kT0, 1.1, 1.9)), Status::kAccepted);
  EXPECT_NE(f.state(), before.state());
}

TEST(EkfCore, PersistentGpsDisagreementReinitialisesThePosition) {
  ekf::EkfConfig cfg;
  cfg.gps_reinit_after = 3;
  ekf::EkfCore f(cfg);
  mrpt::poses::CPosePDFGaussian pose;
  pose.mean = mrpt::poses::CPose2D(1.0, 2.0, 0.5);
  pose.cov.setDiagonal(std::vector<double>{0.01, 0.01, 0.001});
  ASSERT_EQ(f.reset(kT0, pose), Status::kAccepted);
  EXPECT_EQ(f.update(fix(kT0, 11.0, 2.0)), Status::kRejectedOutlier);
  EXPECT_EQ(f.update(fix(kT0, 1.0, 2.0)), Status::kAccepted);  // the streak is broken
  EXPECT_EQ(f.update(fix(kT0, 11.0, 2.0)), Status::kRejectedOutlier);
  EXPECT_EQ(f.update(fix(kT0, 11.0, 2.0)), Status::kRejectedOutlier);
  EXPECT_EQ(f.update(fix(kT0, 11.0, 2.0)), Status::kInitialized);
  EXPECT_DOUBLE_EQ(f.state()(0), 11.0);
  expectHealthy(f);
}

TEST(EkfCore, YawUpdateWrapsAroundPi) {
  ekf::EkfCore f;
  mrpt::poses::CPosePDFGaussian pose;
  pose.mean = mrpt::poses::CPose2D(0.0, 0.0, M_PI - 0.05);
  pose.cov.setDiagonal(std::vector<double>{0.01, 0.01, 0.01});
  ASSERT_EQ(f.reset(kT0, pose), Status::kAccepted);
  ekf::ImuMeasurement imu;
  imu.stamp = kT0;
  imu.has_yaw = true;
  imu.yaw = -M_PI + 0.05;  // 0.1 rad away across the cut
  imu.yaw_variance = 0.01;
  imu.yaw_rate_variance = 1e-4;
  ASSERT_EQ(f.update(imu), Status::kAccepted);
  EXPECT_NEAR(std::abs(f.state()(2)), M_PI, 1e-3);
  expectHealthy(f);
}

TEST(EkfCore, CommandDrivesVelocitiesAndOdometryCorrectsThem) {
  ekf::EkfCore f = startedFilter();
  f.setCommand({0.4, 0.2});
  ASSERT_EQ(f.predictTo(kT0 + kTick), Status::kAccepted);
  EXPECT_DOUBLE_EQ(f.twist()(0), 0.4);
  EXPECT_DOUBLE_EQ(f.twist()(1), 0.2);
  ekf::OdomTwistMeasurement odom;
  odom.stamp = kT0 + kTick;
  odom.twist << 0.35, 0.2;
  odom.covariance = 1e-4 * Eigen::Matrix2d::Identity();
  ASSERT_EQ(f.update(odom), Status::kAccepted);
  EXPECT_LT(f.twist()(0), 0.4);
  EXPECT_GT(f.twist()(0), 0.35);
  expectHealthy(f);
}

TEST(EkfCore, PStepPredictionEqualsRepeatedMotionModel) {
  ekf::EkfCore f = startedFilter();
  f.setCommand({0.5, 0.3});
  ASSERT_EQ(f.predictTo(kT0 + kTick), Status::kAccepted);
  const int steps = 5;
  const double period = 0.1;
  const auto ahead = f.predictAhead(steps, period);
  ASSERT_EQ(ahead.size(), static_cast<size_t>(steps));

  ekf::StateVector x = f.state();
  ekf::StateMatrix P = f.covariance();
  ekf::MotionInput u;
  u.dt = period;
  u.command = f.command();
  u.blend = 1.0;
  for (int p = 0; p < steps; ++p) {
    const ekf::StateVector expected = ekf::propagate(x, u);
    f.propagateCovariance(x, P, period);
    EXPECT_EQ(ahead[p].horizon, p + 1);
    EXPECT_EQ(ahead[p].stamp, kT0 + kTick + (p + 1) * kTick);
    EXPECT_LT((ahead[p].x - expected).norm(), 1e-12);
    EXPECT_EQ(ahead[p].P, P);
  }
  // Predicting ahead must not touch the filter; predicting tick by tick does the same.
  ekf::EkfCore g = f;
  ASSERT_EQ(g.predictTo(kT0 + 2 * kTick), Status::kAccepted);
  ASSERT_EQ(g.predictTo(kT0 + 3 * kTick), Status::kAccepted);
  EXPECT_LT((g.state() - ahead[1].x).norm(), 1e-12);
  EXPECT_LT((g.covariance() - ahead[1].P).norm(), 1e-12);
  EXPECT_EQ(f.stamp(), kT0 + kTick);
}

TEST(EkfCore, CovarianceStaysPositiveDefiniteWithZeroVarianceSensors) {
  ekf::EkfCore f = startedFilter();
  for (int k = 1; k <= 200; ++k) {
    const ekf::Stamp t = kT0 + k * kTick;
    f.setCommand({0.3, 0.0});
    ekf::OdomTwistMeasurement odom;
    odom.stamp = t;
    odom.twist << 0.3, 0.0;
    odom.covariance.setZero();  // floored to min_variance
    ASSERT_TRUE(ekf::accepted(f.update(odom)));
    ASSERT_TRUE(ekf::accepted(f.update(fix(t, f.state()(0), f.state()(1), 0.0))));
    expectHealthy(f);
  }
}
