#include <gtest/gtest.h>

#include <cmath>

#include "ekf_dqn_sim/simulator.h"
#include "test_helpers.h"

using namespace ekf_dqn_sim;

namespace {
WorldConfig lineWorld() {
  // Targets on the +x axis in the order green (2 m), white (4 m), black (6 m).
  WorldConfig w = test::openWorld();
  for (int i = 0; i < 3; ++i) w.targets[i].center = {2.0 * (i + 1), 0.0};
  return w;
}
}  // namespace

TEST(Mission, WallCollisionEndsEpisode) {
  WorldConfig w = test::openWorld();
  w.boxes.push_back(test::box("block", 1.5, 0.0, 0.2, 2.0));
  Simulator sim(w, SimConfig{});
  int ticks = 0;
  while (!sim.output().mission.done && ticks < 100) sim.step({3.0, 3.0}), ++ticks;
  const MissionState& m = sim.output().mission;
  EXPECT_TRUE(m.done);
  EXPECT_TRUE(m.collided);
  EXPECT_FALSE(m.hit_person);
  EXPECT_EQ(m.termination, Termination::kCollision);
  EXPECT_NE(m.reason.find("block"), std::string::npos);
  // Front face at 1.4 m, body half-length 0.2275 m: contact near x = 1.17.
  EXPECT_NEAR(sim.output().truth.x, 1.4 - 0.2275, 0.03);
  const Pose2D p = sim.output().truth;
  sim.step({3.0, 3.0});  // ignored after done
  EXPECT_EQ(sim.output().truth.x, p.x);
}

TEST(Mission, PersonContactIsHitPerson) {
  WorldConfig w = test::openWorld();
  PersonSpec p;
  p.name = "bob";
  p.path = {{1.5, 0.0}};
  w.people.push_back(p);
  Simulator sim(w, SimConfig{});
  for (int i = 0; i < 100 && !sim.output().mission.done; ++i) sim.step({3.0, 3.0});
  EXPECT_TRUE(sim.output().mission.hit_person);
  EXPECT_FALSE(sim.output().mission.collided);
  EXPECT_EQ(sim.output().mission.termination, Termination::kPerson);
}

TEST(Mission, TargetsInOrderAndSuccess) {
  Simulator sim(lineWorld(), SimConfig{});
  double total_progress = 0.0;
  int reached_events = 0;
  while (!sim.output().mission.done) {
    sim.step({3.0, 3.0});
    total_progress += sim.output().mission.progress;
    reached_events += sim.output().mission.target_reached;
  }
  const MissionState& m = sim.output().mission;
  EXPECT_EQ(m.termination, Termination::kSuccess);
  EXPECT_EQ(m.targets_reached, 3);
  EXPECT_EQ(m.next_target, 3);
  EXPECT_EQ(reached_events, 3);
  EXPECT_DOUBLE_EQ(m.distance_to_target, 0.0);
  // Each leg earns its length minus the trigger radius left when it fires.
  EXPECT_NEAR(total_progress, 6.0 - 0.35, 0.07);
}

TEST(Mission, OutOfOrderTargetDoesNotCount) {
  WorldConfig w = lineWorld();
  std::swap(w.targets[0].center, w.targets[1].center);  // white is passed first now
  Simulator sim(w, SimConfig{});
  // Drive through the 2 m target (now "white", second in order).
  for (int i = 0; i < 80; ++i) sim.step({3.0, 3.0});
  EXPECT_GT(sim.output().truth.x, 2.0);
  EXPECT_EQ(sim.output().mission.targets_reached, 0);
  EXPECT_EQ(sim.output().mission.nextTargetName(sim.world().targets), "green");
}

TEST(Mission, ProgressIsDistanceDecrease) {
  Simulator sim(lineWorld(), SimConfig{});
  const double d0 = sim.output().mission.distance_to_target;
  EXPECT_NEAR(d0, 2.0, 1e-9);
  sim.step({3.0, 3.0});
  EXPECT_NEAR(sim.output().mission.progress, 0.02925, 1e-5);
  EXPECT_NEAR(sim.output().mission.distance_to_target, d0 - 0.02925, 1e-5);
  sim.step({-3.0, -3.0});  // backwards: negative progress
  EXPECT_NEAR(sim.output().mission.progress, -0.02925, 1e-5);
}

TEST(Mission, TimeoutAtMaxSteps) {
  SimConfig c;
  c.max_steps = 30;
  Simulator sim(test::openWorld(), c);
  for (int i = 0; i < 30; ++i) {
    EXPECT_FALSE(sim.output().mission.done);
    sim.step({1.0, 1.5});
  }
  EXPECT_TRUE(sim.output().mission.done);
  EXPECT_EQ(sim.output().mission.termination, Termination::kTimeout);
  EXPECT_EQ(sim.output().mission.tick, 30u);
}

TEST(Mission, ResetAfterCollisionStartsClean) {
  WorldConfig w = test::openWorld();
  w.boxes.push_back(test::box("block", 1.5, 0.0, 0.2, 2.0));
  Simulator sim(w, SimConfig{});
  while (!sim.output().mission.done) sim.step({3.0, 3.0});
  ASSERT_TRUE(sim.output().mission.collided);
  sim.reset(1);
  sim.step({3.0, 3.0});
  EXPECT_FALSE(sim.output().mission.done);
  EXPECT_FALSE(sim.output().mission.collided);
  EXPECT_EQ(sim.output().mission.tick, 1u);
}

TEST(Mission, WalkingPersonRunsIntoAStandingRobot) {
  WorldConfig w = test::openWorld();
  PersonSpec p;
  p.name = "walker";
  p.mode = PathMode::kReverse;
  p.speed = 0.5;
  p.path = {{1.0, -2.0}, {1.0, 2.0}};  // crosses x = 1 m
  w.people.push_back(p);
  Simulator sim(w, SimConfig{});
  ASSERT_TRUE(sim.reset(0, false, Pose2D{1.0, 1.0, 0.0}).ok);  // standing on its line
  for (int i = 0; i < 200 && !sim.output().mission.done; ++i) sim.step({0.0, 0.0});
  EXPECT_TRUE(sim.output().mission.hit_person);
  EXPECT_EQ(sim.output().mission.termination, Termination::kPerson);
  EXPECT_NE(sim.output().mission.reason.find("walker"), std::string::npos);
}

TEST(Mission, InitialPoseEstimateIsExactUnlessNoiseIsOn) {
  SimConfig exact;
  Simulator a(test::openWorld(), exact);
  ASSERT_TRUE(a.reset(5).ok);
  EXPECT_EQ(a.output().start_estimate.x, a.output().truth.x);
  EXPECT_EQ(a.output().start_estimate.theta, a.output().truth.theta);
  const auto gps_exact = a.output().gps;

  SimConfig noisy;
  noisy.initialpose_noise = true;
  noisy.start_sigma_xy = 0.1;
  noisy.start_sigma_theta = 0.2;
  Simulator b(test::openWorld(), noisy), c(test::openWorld(), noisy);
  ASSERT_TRUE(b.reset(5).ok);
  ASSERT_TRUE(c.reset(5).ok);
  const Pose2D truth = b.output().truth;
  const Pose2D reported = b.output().start_estimate;
  EXPECT_NE(reported.x, truth.x);
  EXPECT_NE(reported.theta, truth.theta);
  EXPECT_LT(std::hypot(reported.x - truth.x, reported.y - truth.y), 0.6);  // 6 sigma of 0.1
  EXPECT_LT(std::fabs(reported.theta - truth.theta), 1.2);
  // Seeded: the same seed reports the same estimate; the truth and the GPS do not move.
  EXPECT_EQ(c.output().start_estimate.x, reported.x);
  EXPECT_EQ(truth.x, a.output().truth.x);
  ASSERT_EQ(gps_exact.has_value(), b.output().gps.has_value());
  if (gps_exact) {
    EXPECT_EQ(gps_exact->east, b.output().gps->east);
  }
  ASSERT_TRUE(b.reset(6).ok);
  EXPECT_NE(b.output().start_estimate.x, reported.x);
}
