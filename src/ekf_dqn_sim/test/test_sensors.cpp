#include <ekf_dqn_common/wgs84_fixture.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ekf_dqn_sim/camera.h"
#include "ekf_dqn_sim/geometry.h"
#include "ekf_dqn_sim/physics_world.h"
#include "ekf_dqn_sim/simulator.h"
#include "test_helpers.h"

using namespace ekf_dqn_sim;

namespace {
struct Stats {
  double mean = 0, sd = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= v.size();
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(s.sd / (v.size() - 1));
  return s;
}
constexpr int kSamples = 20000;
}  // namespace

TEST(Gps, WgsRoundTripAndNoiseStatistics) {
  GpsConfig c;
  GpsModel gps(c);
  gps.reset(11);
  const Pose2D truth{3.0, -2.0, 0.0};
  std::vector<double> e, n;
  for (int i = 0; i < kSamples; ++i) {
    const auto f = gps.measure(truth);
    ASSERT_TRUE(f.has_value());
    double x, y, z;
    wgs84ToEnu(f->latitude, f->longitude, f->altitude, c.datum_latitude, c.datum_longitude,
               c.datum_altitude, x, y, z);
    ASSERT_NEAR(x, f->east, 1e-4);
    ASSERT_NEAR(y, f->north, 1e-4);
    e.push_back(x);
    n.push_back(y);
  }
  EXPECT_NEAR(stats(e).mean, 3.0, 0.01);
  EXPECT_NEAR(stats(n).mean, -2.0, 0.01);
  EXPECT_NEAR(stats(e).sd, 0.25, 0.01);
  EXPECT_NEAR(stats(n).sd, 0.25, 0.01);
}

// The fixes the simulator makes (ENU -> WGS84) and its inverse agree with PROJ's (the
// learner's) to a millimetre over the track and over a 10 km square.
TEST(Gps, Wgs84ConversionsAgreeWithProj) {
  const auto f = ekf_dqn_common::loadWgs84Fixture(WGS84_FIXTURE);
  const auto& d = f.datum;
  ASSERT_GT(f.points.size(), 1000u);
  double worst_enu = 0.0, worst_fix = 0.0;
  for (const auto& p : f.points) {
    double e, n, u;
    wgs84ToEnu(p[0], p[1], p[2], d[0], d[1], d[2], e, n, u);
    worst_enu = std::max(worst_enu, std::hypot(std::hypot(e - p[3], n - p[4]), u - p[5]));
    double lat, lon, alt;
    enuToWgs84(p[3], p[4], p[5], d[0], d[1], d[2], lat, lon, alt);
    // Degrees to metres: a degree of latitude is ~111 km, of longitude here ~85 km.
    const double north = (lat - p[0]) * 111e3, east = (lon - p[1]) * 85e3;
    worst_fix = std::max(worst_fix, std::hypot(std::hypot(east, north), alt - p[2]));
  }
  EXPECT_LT(worst_enu, f.tolerance_m);
  EXPECT_LT(worst_fix, f.tolerance_m);
}

TEST(Gps, BiasAndDropout) {
  GpsConfig c;
  c.bias_east = 1.0;
  c.dropout = 0.3;
  GpsModel gps(c);
  gps.reset(5);
  std::vector<double> e;
  int dropped = 0;
  for (int i = 0; i < kSamples; ++i) {
    const auto f = gps.measure({});
    if (!f) {
      ++dropped;
      continue;
    }
    e.push_back(f->east);
  }
  EXPECT_NEAR(stats(e).mean, 1.0, 0.01);
  EXPECT_NEAR(dropped / double(kSamples), 0.3, 0.015);
}

TEST(Imu, GyroNoiseAndBiasWalk) {
  ImuConfig c;
  c.gyro_bias_initial = 0.0;
  c.gyro_bias_walk = 0.0;
  ImuModel imu(c);
  imu.reset(2);
  std::vector<double> g, ay;
  for (int i = 0; i < kSamples; ++i) {
    const auto s = imu.measure({0.3, 0.5}, {0.3, 0.5}, 0.1, true);
    g.push_back(s->gyro_z);
    ay.push_back(s->accel[1]);
  }
  EXPECT_NEAR(stats(g).mean, 0.5, 0.001);
  EXPECT_NEAR(stats(g).sd, 0.01, 0.0005);
  EXPECT_NEAR(stats(ay).mean, 0.15, 0.002);  // centripetal v * omega

  // Bias random walk: after T seconds its spread is walk * sqrt(T).
  c.gyro_bias_walk = 0.01;
  std::vector<double> bias;
  for (int run = 0; run < 2000; ++run) {
    ImuModel m(c);
    m.reset(run);
    std::optional<ImuSample> s;
    for (int i = 0; i < 101; ++i) s = m.measure({}, {}, 0.1, true);
    bias.push_back(s->gyro_bias);
  }
  EXPECT_NEAR(stats(bias).sd, 0.01 * std::sqrt(10.0), 0.01 * std::sqrt(10.0) * 0.07);
}

TEST(Odom, SlipNoiseStatistics) {
  OdomConfig c;
  const RobotParams r;
  OdomModel odom(c, r);
  odom.reset(9);
  std::vector<double> v;
  for (int i = 0; i < kSamples; ++i) v.push_back(odom.update({3.0, 3.0}, 0.1, true)->twist.v);
  // Each wheel off by 2 %: v's relative sigma is 2 % / sqrt(2).
  EXPECT_NEAR(stats(v).mean, 0.2925, 0.0005);
  EXPECT_NEAR(stats(v).sd, 0.2925 * 0.02 / std::sqrt(2.0), 0.0003);
}

TEST(Odom, IntegratesFromOriginEachEpisode) {
  Simulator sim(test::openWorld(), SimConfig{});
  sim.reset(1, false, Pose2D{1.0, 1.0, 1.0});
  EXPECT_EQ(sim.output().odom->pose.x, 0.0);
  for (int i = 0; i < 50; ++i) sim.step({3.0, 3.0});
  EXPECT_NEAR(sim.output().odom->pose.x, 50 * 0.02925, 0.05);
  EXPECT_NEAR(sim.output().odom->pose.y, 0.0, 0.05);
}

TEST(Sonar, FrontSonarsSeeAWallAtKnownRange) {
  WorldConfig w = test::openWorld();
  w.boxes.push_back(test::box("front", 2.5, 0.0, 1.0, 6.0));  // face at x = 2.0
  SimConfig c;
  c.sonar.sigma = 0.0;
  Simulator sim(w, c);
  const auto& s = *sim.output().sonar;
  const auto& ring = p3dxSonarRing();
  for (int i : {3, 4}) {
    const double expected = (2.0 - ring[i].x) / std::cos(ring[i].yaw);
    EXPECT_NEAR(s.range[i], expected, 1e-3) << "sonar " << i;
  }
  for (int i : {9, 10, 11, 12, 13, 14}) EXPECT_DOUBLE_EQ(s.range[i], 5.0) << "sonar " << i;
}

TEST(Sonar, EchoesOffAPersonAtTheCrossSectionOfItsHeight) {
  WorldConfig w = test::openWorld();
  PersonSpec p;
  p.name = "standing";
  p.path = {{2.0, 0.0}};  // radius 0.2, 1.75 m tall
  w.people.push_back(p);
  const RayCaster rays(w, CameraConfig{});
  // At 0.19 m the ray cuts the lower cap, a circle of radius sqrt(0.2^2 - 0.01^2).
  EXPECT_NEAR(rays.horizontalRange(0, 0, 0.19, 1, 0, 5.0), 2.0 - std::sqrt(0.04 - 0.0001), 1e-12);
  EXPECT_NEAR(rays.horizontalRange(0, 0, 1.0, 1, 0, 5.0), 1.8, 1e-12);
  EXPECT_EQ(rays.horizontalRange(0, 0, 1.8, 1, 0, 5.0), -1.0);   // over the head
  EXPECT_EQ(rays.horizontalRange(0, 0, 1.0, 1, 0, 1.5), -1.0);   // beyond the range
  EXPECT_EQ(rays.horizontalRange(0, 0, 1.0, -1, 0, 5.0), -1.0);  // behind the origin
}

// Random horizontal rays through yawed crates and people, at a cap's height and at the
// cylinder's: the echo lies on a surface and every point before it is free (marched at
// 5 mm), and a miss is free all the way. Against the Bullet ray test the sonar used before:
// where both see the same surface they agree to a millimetre; Bullet's convex cast also
// reports echoes up to a few centimetres off a surface, which is why it is not the reference.
TEST(Sonar, ExactRaysHitTheFirstSurfaceAndAgreeWithBullet) {
  WorldConfig w = test::openWorld();
  Rng rng(11);
  std::uniform_real_distribution<double> u(-4.0, 4.0), yaw(-3.14, 3.14);
  for (int i = 0; i < 8; ++i) {
    BoxSpec b = test::box("crate" + std::to_string(i), u(rng), u(rng), 0.6, 0.4, 0.5);
    b.yaw = yaw(rng);
    w.boxes.push_back(b);
    PersonSpec p;
    p.name = "person" + std::to_string(i);
    p.path = {{u(rng), u(rng)}};
    w.people.push_back(p);
  }
  const RayCaster rays(w, CameraConfig{});
  const PhysicsWorld bullet(w, RobotParams{});
  // Surface distance of p to everything the ray at height z can hit (<= 0 inside).
  auto clearance = [&](const Vec2& p, double z) {
    double best = 1e9;
    for (const auto& b : w.boxes)
      if (z <= b.size_z) best = std::min(best, circleBoxDistance(p, b));
    for (const auto& q : w.people) {
      const double cap = z < q.radius ? q.radius - z : 0.0;
      best = std::min(best, std::hypot(p.x - q.path[0].x, p.y - q.path[0].y) -
                                std::sqrt(q.radius * q.radius - cap * cap));
    }
    return best;
  };
  std::vector<double> gaps;
  int hits = 0, misses = 0;
  for (int k = 0; k < 600; ++k) {
    const double ox = u(rng), oy = u(rng), z = k % 2 ? 0.19 : 0.45, a = yaw(rng);
    const double dx = std::cos(a), dy = std::sin(a);
    if (clearance({ox, oy}, z) <= 0.0) continue;  // starts inside something
    const double exact = rays.horizontalRange(ox, oy, z, dx, dy, 5.0);
    const double free_to = exact < 0.0 ? 5.0 : exact;
    for (double s = 0.0; s < free_to - 1e-6; s += 0.005)
      ASSERT_GT(clearance({ox + s * dx, oy + s * dy}, z), 0.0) << "ray " << k << " at " << s;
    if (exact < 0.0) {
      ++misses;
      continue;
    }
    ++hits;
    ASSERT_NEAR(clearance({ox + exact * dx, oy + exact * dy}, z), 0.0, 1e-9) << "ray " << k;
    const double reference = bullet.rayDistance(ox, oy, z, ox + 5 * dx, oy + 5 * dy, z);
    if (reference >= 0.0) gaps.push_back(std::abs(exact - reference));
  }
  EXPECT_GT(hits, 100);
  EXPECT_GT(misses, 100);
  std::sort(gaps.begin(), gaps.end());
  EXPECT_LT(gaps[gaps.size() / 2], 1e-3);
  EXPECT_LT(gaps[gaps.size() * 9 / 10], 0.03);
}

TEST(Rates, GpsAtFiveHertzEverythingElseEveryTick) {
  Simulator sim(test::openWorld(), SimConfig{});
  int gps = 0, imu = 0, odom = 0, sonar = 0, cam = 0;
  for (int i = 0; i < 100; ++i) {
    sim.step({3.0, 3.0});
    gps += sim.output().gps.has_value();
    imu += sim.output().imu.has_value();
    odom += sim.output().odom.has_value();
    sonar += sim.output().sonar.has_value();
    cam += sim.output().camera_due;
  }
  EXPECT_EQ(gps, 50);
  EXPECT_EQ(imu, 100);
  EXPECT_EQ(odom, 100);
  EXPECT_EQ(sonar, 100);
  EXPECT_EQ(cam, 100);
}
