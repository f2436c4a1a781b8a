#include <ekf_dqn_common/wgs84_fixture.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ekf_dqn_estimation/geo_datum.h"

namespace ekf = ekf_dqn_estimation;

TEST(GeoDatum, DatumIsTheOriginAndAxesPointEastNorth) {
  const ekf::GeoDatum d{-22.0, -47.9, 800.0};
  EXPECT_LT(ekf::geodeticToEnu(d, d.latitude, d.longitude, d.altitude).norm(), 1e-6);
  // One micro-degree is ~0.11 m of latitude and ~0.103 m of longitude at 22 deg S.
  const Eigen::Vector3d north = ekf::geodeticToEnu(d, d.latitude + 1e-5, d.longitude, d.altitude);
  EXPECT_NEAR(north.x(), 0.0, 1e-3);
  EXPECT_NEAR(north.y(), 1.106, 0.01);
  const Eigen::Vector3d east = ekf::geodeticToEnu(d, d.latitude, d.longitude + 1e-5, d.altitude);
  EXPECT_NEAR(east.x(), 1.0324, 0.01);
  EXPECT_NEAR(east.y(), 0.0, 1e-3);
}

// The EKF's conversion agrees with PROJ's (the learner's) to a millimetre over the track and
// over a 10 km square.
TEST(GeoDatum, AgreesWithProjOverTheTrackAndTenKilometres) {
  const auto f = ekf_dqn_common::loadWgs84Fixture(WGS84_FIXTURE);
  const ekf::GeoDatum d{f.datum[0], f.datum[1], f.datum[2]};
  ASSERT_GT(f.points.size(), 1000u);
  double worst = 0.0;
  for (const auto& p : f.points) {
    const Eigen::Vector3d enu = ekf::geodeticToEnu(d, p[0], p[1], p[2]);
    worst = std::max(worst, (enu - Eigen::Vector3d(p[3], p[4], p[5])).norm());
  }
  EXPECT_LT(worst, f.tolerance_m);
}
