// The ROS-free checks that name an input's unusable field and guard every output.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "ekf_dqn_estimation/input_checks.h"

namespace ekf_dqn_estimation {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(FieldCheck, NamesEveryNonFiniteFieldAndNothingElse) {
  FieldCheck c;
  c.finite({{"a", 1.0}, {"b", kNan}, {"c", -kInf}, {"d", 0.0}});
  ASSERT_EQ(c.problems().size(), 2u);
  EXPECT_EQ(c.problems()[0], "b is not finite (nan)");
  EXPECT_EQ(c.problems()[1], "c is not finite (-inf)");
  EXPECT_EQ(c.describe(), "b is not finite (nan); c is not finite (-inf)");
  EXPECT_FALSE(c.ok());
  EXPECT_TRUE(FieldCheck().finite({{"x", 1e308}}).ok());
  EXPECT_EQ(FieldCheck().describe(), "");
}

TEST(FieldCheck, EntriesAreNamedByIndexAndOnlyTheReadOnesChecked) {
  double cov[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  cov[5] = kInf;
  EXPECT_EQ(FieldCheck().finiteEntries("cov", cov, 9).describe(), "cov[5] is not finite (inf)");
  // Only entries 0 and 8 are read: entry 5 does not matter.
  EXPECT_TRUE(FieldCheck().finiteEntries("cov", cov, 9, {0, 8}).ok());
  cov[8] = kNan;
  EXPECT_EQ(FieldCheck().finiteEntries("cov", cov, 9, {0, 8}).describe(),
            "cov[8] is not finite (nan)");
  // An index past the array is never read.
  EXPECT_TRUE(FieldCheck().finiteEntries("cov", cov, 3, {7}).ok());
}

TEST(FieldCheck, QuaternionMustBeFiniteAndUnit) {
  EXPECT_TRUE(FieldCheck().unitQuaternion("q", 0, 0, 0, 1).ok());
  EXPECT_TRUE(FieldCheck().unitQuaternion("q", 0, 0, std::sqrt(0.5), std::sqrt(0.5)).ok());
  for (double bad : {kNan, kInf, -kInf}) {
    EXPECT_EQ(FieldCheck().unitQuaternion("q", 0, 0, bad, 1).describe(),
              "q is not a finite unit quaternion");
  }
  EXPECT_FALSE(FieldCheck().unitQuaternion("q", 0, 0, 0, 0).ok());  // default-constructed
  EXPECT_FALSE(isUnitQuaternion(0, 0, 0, 1.01));
  EXPECT_TRUE(isUnitQuaternion(0, 0, 0, 1.0 + 0.5 * kQuaternionTolerance));
}

TEST(OutputGuard, NamesTheFirstNonFiniteStateOrCovarianceEntry) {
  StateVector x = StateVector::Zero();
  StateMatrix P = StateMatrix::Identity();
  EXPECT_FALSE(nonFiniteEstimate(x, P));
  x(kY) = kNan;
  EXPECT_EQ(*nonFiniteEstimate(x, P), "state[1] is not finite (nan)");
  x(kY) = 0.0;
  P(3, 4) = kInf;
  EXPECT_EQ(*nonFiniteEstimate(x, P, "ekf/odom"), "ekf/odom covariance(3,4) is not finite (inf)");
  std::vector<PredictedEstimate> ahead(2);
  ahead[0].horizon = 1;
  ahead[1].horizon = 2;
  EXPECT_FALSE(nonFinitePredictions(ahead));
  ahead[1].x(kYaw) = -kInf;
  EXPECT_EQ(*nonFinitePredictions(ahead), "prediction 2 state[2] is not finite (-inf)");
}

// The filter behind the guard: a non-finite measurement of any kind leaves the state as it
// was, so what would be published stays finite.
TEST(OutputGuard, NoNonFiniteMeasurementMakesTheEstimateNonFinite) {
  EkfCore core;
  core.reset(0);
  GpsMeasurement fix;
  fix.stamp = secondsToStamp(0.1);
  fix.position = Eigen::Vector2d(1.0, 2.0);
  ASSERT_TRUE(accepted(core.update(fix)));
  Stamp t = fix.stamp;
  for (double bad : {kNan, kInf, -kInf}) {
    t += secondsToStamp(0.1);
    GpsMeasurement g = fix;
    g.stamp = t;
    g.position.x() = bad;
    EXPECT_FALSE(accepted(core.update(g)));
    g.position.x() = 1.0;
    g.covariance(0, 1) = g.covariance(1, 0) = bad;
    EXPECT_FALSE(accepted(core.update(g)));
    ImuMeasurement imu;
    imu.stamp = t;
    imu.yaw_rate = bad;
    EXPECT_FALSE(accepted(core.update(imu)));
    imu.yaw_rate = 0.0;
    imu.has_yaw = true;
    imu.yaw = bad;
    EXPECT_FALSE(accepted(core.update(imu)));
    OdomTwistMeasurement odom;
    odom.stamp = t;
    odom.twist(1) = bad;
    EXPECT_FALSE(accepted(core.update(odom)));
    odom.twist(1) = 0.0;
    odom.covariance(1, 1) = bad;
    EXPECT_FALSE(accepted(core.update(odom)));
    mrpt::poses::CPosePDFGaussian pose;
    pose.mean = mrpt::poses::CPose2D(bad, 0.0, 0.0);
    EXPECT_FALSE(accepted(core.reset(t, pose)));
    EXPECT_FALSE(nonFiniteEstimate(core.state(), core.covariance()));
    EXPECT_FALSE(nonFinitePredictions(core.predictAhead(2, 0.5)));
  }
}

}  // namespace
}  // namespace ekf_dqn_estimation
