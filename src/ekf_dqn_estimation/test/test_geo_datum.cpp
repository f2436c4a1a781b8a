#include <cmath>

#include <gtest/gtest.h>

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
