#include <gtest/gtest.h>

#include <cmath>

#include "ekf_dqn_safety/person_locator.h"

using namespace ekf_dqn_safety;

TEST(CameraGeometry, ColumnsAndDepthToBaseLink) {
  // The simulator's camera: 80 columns over 57 degrees, 0.10 m ahead of base_link.
  const CameraGeometry g = CameraGeometry::fromFov(57.0, 80, 0.10, 0.0);
  const PersonPoint centre = g.toBase(g.cx, 2.0);
  EXPECT_NEAR(centre.x, 2.10, 1e-12);
  EXPECT_NEAR(centre.y, 0.0, 1e-12);
  // The left edge of the image (column -0.5) lies on the half field of view, to the left.
  const PersonPoint left = g.toBase(-0.5, 2.0);
  EXPECT_NEAR(std::atan2(left.y, left.x - 0.10), 28.5 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(g.bearing(-0.5), 28.5 * M_PI / 180.0, 1e-9);
  EXPECT_LT(g.toBase(79.0, 2.0).y, 0.0);
  EXPECT_NEAR(g.bearing(79.5), -28.5 * M_PI / 180.0, 1e-9);
}

TEST(CameraGeometry, ScaledToAnotherWidthKeepsTheFieldOfView) {
  const CameraGeometry g = CameraGeometry::fromFov(57.0, 80, 0.10, 0.02);
  const CameraGeometry wide = g.scaledTo(640);
  const CameraGeometry direct = CameraGeometry::fromFov(57.0, 640, 0.10, 0.02);
  EXPECT_NEAR(wide.fx, direct.fx, 1e-9);
  EXPECT_NEAR(wide.cx, direct.cx, 1e-9);
  EXPECT_EQ(wide.width, 640);
  EXPECT_NEAR(wide.bearing(-0.5), 28.5 * M_PI / 180.0, 1e-9);
  EXPECT_DOUBLE_EQ(wide.mount_y, 0.02);
  // Unknown width: nothing to scale from.
  CameraGeometry unknown = g;
  unknown.width = 0;
  EXPECT_DOUBLE_EQ(unknown.scaledTo(640).fx, g.fx);
}
