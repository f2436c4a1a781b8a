#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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
