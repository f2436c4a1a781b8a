#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "ekf_dqn_sim/simulator.h"
#include "test_helpers.h"

using namespace ekf_dqn_sim;

namespace {
WorldConfig wallAhead(double face_x) {
  WorldConfig w = test::openWorld();
  BoxSpec b = test::box("front", face_x + 0.5, 0.0, 1.0, 20.0, 2.0);
  b.color = {200, 10, 10};
  w.boxes.push_back(b);
  return w;
}
}  // namespace

TEST(Camera, DepthOfAWallAtKnownDistance) {
  Simulator sim(wallAhead(3.0), SimConfig{});
  RgbdFrame f;
  sim.renderCameraExact(f);
  ASSERT_EQ(f.width, 80);
  ASSERT_EQ(f.height, 60);
  const double expected = 3.0 - sim.config().camera.mount_x;
  // Depth is along the optical axis, so every pixel on a fronto-parallel wall
  // reads the same value; rows below the horizon that see the floor first are
  // closer.
  for (int u = 0; u < 80; ++u) {
    EXPECT_NEAR(f.depth[30 * 80 + u], expected, 1e-5) << "u=" << u;
  }
  EXPECT_NEAR(f.depth[0], expected, 1e-5);  // top-left corner still on the 2 m wall
  EXPECT_GT(f.rgb[30 * 80 * 3], 100);       // red channel of the wall
  EXPECT_LT(f.depth[59 * 80 + 40], expected);
}

TEST(Camera, FloorDepthMatchesGeometry) {
  Simulator sim(test::openWorld(), SimConfig{});
  RgbdFrame f;
  sim.renderCameraExact(f);
  const Intrinsics k = cameraIntrinsics(sim.config().camera);
  const int v = 59;
  const double down = (v - k.cy) / k.fy;
  EXPECT_NEAR(f.depth[v * 80 + 40], sim.config().camera.mount_z / down, 1e-5);
}

TEST(Camera, PersonIsVisibleAndNearerThanTheWall) {
  WorldConfig w = wallAhead(4.0);
  PersonSpec p;
  p.name = "p";
  p.path = {{2.0, 0.0}};
  p.color = {0, 0, 250};
  w.people.push_back(p);
  Simulator sim(w, SimConfig{});
  RgbdFrame f;
  sim.renderCameraExact(f);
  const size_t centre = 30 * 80 + 40;
  EXPECT_NEAR(f.depth[centre], 2.0 - 0.2 - 0.1, 0.01);
  EXPECT_GT(f.rgb[centre * 3 + 2], 150);
}

TEST(Camera, KinectNoiseAndHoles) {
  Simulator sim(wallAhead(3.0), SimConfig{});
  RgbdFrame f;
  ASSERT_TRUE(sim.renderCamera(f));
  int holes = 0, n = 0;
  double sum = 0, sum2 = 0;
  for (int u = 0; u < 80; ++u) {
    for (int v = 0; v < 25; ++v) {
      const float d = f.depth[v * 80 + u];
      if (std::isnan(d)) {
        ++holes;
        continue;
      }
      sum += d, sum2 += d * d, ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  const double z = 2.9, sigma = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
  EXPECT_NEAR(mean, z, 0.002);
  EXPECT_NEAR(sd, sigma, sigma * 0.15);
  EXPECT_LT(holes, 60);  // 1 % of 2000 pixels, with slack
  // Same tick, same seed: same frame.
  RgbdFrame g;
  sim.renderCamera(g);
  EXPECT_EQ(0, std::memcmp(f.depth.data(), g.depth.data(), f.depth.size() * sizeof(float)));
}
