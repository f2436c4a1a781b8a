// The sonar cloud reader: the simulator's x, y, z, range float32 layout, and every way a
// cloud can be malformed without taking the node down.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "ekf_dqn_safety/sonar_points.h"

using namespace ekf_dqn_safety;

namespace {

struct Cloud {
  std::vector<std::uint8_t> bytes;
  CloudView view;
};

// Points of (x, y, z, range) float32, 16 bytes each, as the simulator publishes.
Cloud cloudOf(const std::vector<std::array<float, 4>>& points) {
  Cloud c;
  c.view.fields = {{"x", 0, true}, {"y", 4, true}, {"z", 8, true}, {"range", 12, true}};
  c.view.point_step = 16;
  c.view.points = points.size();
  c.bytes.resize(points.size() * 16);
  for (std::size_t i = 0; i < points.size(); ++i)
    std::memcpy(c.bytes.data() + 16 * i, points[i].data(), 16);
  c.view.data = c.bytes.data();
  c.view.size = c.bytes.size();
  return c;
}

}  // namespace

TEST(SonarPoints, EchoesNearerThanTheRangeOnly) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Cloud c = cloudOf({{1.0f, 0.5f, 0.2f, 1.2f},      // an echo
                           {4.5f, 0.0f, 0.2f, 5.0f},      // max range: no echo
                           {nan, 0.0f, 0.2f, 1.0f},       // unreadable
                           {-0.3f, -0.4f, 0.2f, 0.5f}});  // behind, right
  std::string problem = "stale";
  const auto pts = sonarPoints(c.view, 2.5, &problem);
  EXPECT_EQ(problem, "");
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_FLOAT_EQ(pts[0].x, 1.0f);
  EXPECT_FLOAT_EQ(pts[0].y, 0.5f);
  EXPECT_FLOAT_EQ(pts[1].x, -0.3f);
  EXPECT_FLOAT_EQ(pts[1].y, -0.4f);
}

TEST(SonarPoints, WithoutARangeFieldTheDistanceIsTheRange) {
  Cloud c = cloudOf({{2.0f, 0.0f, 0.0f, 0.1f}, {1.0f, 1.0f, 0.0f, 9.0f}});
  c.view.fields.pop_back();  // no "range": its bytes are padding
  std::string problem;
  const auto pts = sonarPoints(c.view, 1.5, &problem);
  EXPECT_EQ(problem, "");
  ASSERT_EQ(pts.size(), 1u);  // hypot(1, 1) = 1.41 < 1.5; 2.0 is not
  EXPECT_FLOAT_EQ(pts[0].y, 1.0f);
}

TEST(SonarPoints, MalformedCloudsAreRefusedWithAReason) {
  std::string problem;
  Cloud no_y = cloudOf({{1.0f, 0.0f, 0.0f, 1.0f}});
  no_y.view.fields.erase(no_y.view.fields.begin() + 1);
  EXPECT_TRUE(sonarPoints(no_y.view, 2.5, &problem).empty());
  EXPECT_NE(problem.find("x and y"), std::string::npos) << problem;

  Cloud wrong_type = cloudOf({{1.0f, 0.0f, 0.0f, 1.0f}});
  wrong_type.view.fields[0].float32 = false;  // e.g. FLOAT64 x
  EXPECT_TRUE(sonarPoints(wrong_type.view, 2.5, &problem).empty());
  EXPECT_NE(problem.find("float32"), std::string::npos) << problem;

  Cloud outside = cloudOf({{1.0f, 0.0f, 0.0f, 1.0f}});
  outside.view.fields[3].offset = 14;  // range would read past the 16-byte point
  EXPECT_TRUE(sonarPoints(outside.view, 2.5, &problem).empty());
  EXPECT_NE(problem, "");

  Cloud short_data = cloudOf({{1.0f, 0.0f, 0.0f, 1.0f}});
  short_data.view.points = 2;  // says two points, holds one
  EXPECT_TRUE(sonarPoints(short_data.view, 2.5, &problem).empty());
  EXPECT_NE(problem.find("points of 16 bytes"), std::string::npos) << problem;

  Cloud forged = cloudOf({{1.0f, 0.0f, 0.0f, 1.0f}});
  forged.view.points = std::numeric_limits<std::size_t>::max() / 8;  // x 16 would wrap around
  EXPECT_TRUE(sonarPoints(forged.view, 2.5, &problem).empty());
  EXPECT_NE(problem, "");

  Cloud big = cloudOf({{1.0f, 0.0f, 0.0f, 1.0f}});
  big.view.big_endian = true;
  EXPECT_TRUE(sonarPoints(big.view, 2.5, &problem).empty());
  EXPECT_NE(problem.find("big-endian"), std::string::npos) << problem;

  const Cloud fine = cloudOf({{1.0f, 0.0f, 0.0f, 1.0f}});
  EXPECT_EQ(sonarPoints(fine.view, 2.5, &problem).size(), 1u);
  EXPECT_EQ(problem, "") << "a good cloud clears the last problem";
}
