// People who yield (SimConfig::people_yield) wait for a robot standing in their way; blind
// people (the default) walk into it.
#include <gtest/gtest.h>

#include "test_helpers.h"

namespace ekf_dqn_sim {
namespace {

// A walker crossing the robot's start at right angles, 2 m to its right at t = 0.
WorldConfig crossingWorld() {
  WorldConfig w = test::openWorld();
  PersonSpec p;
  p.name = "walker";
  p.radius = 0.2;
  p.speed = 0.5;
  p.mode = PathMode::kLoop;
  p.path = {{0.0, -2.0}, {0.0, 6.0}};
  w.people.push_back(p);
  return w;
}

SimConfig config(bool yield) {
  SimConfig c;
  c.people_yield = yield;
  return c;
}

TEST(PeopleYield, BlindWalkerHitsAStandingRobot) {
  Simulator sim(crossingWorld(), config(false));
  for (int k = 0; k < 100 && !sim.output().mission.done; ++k) sim.step({0.0, 0.0});
  EXPECT_TRUE(sim.output().mission.hit_person);
}

TEST(PeopleYield, YieldingWalkerWaitsThenWalksOnOnceTheRobotHasLeft) {
  Simulator sim(crossingWorld(), config(true));
  for (int k = 0; k < 100; ++k) sim.step({0.0, 0.0});  // 10 s standing in the way
  ASSERT_FALSE(sim.output().mission.done) << sim.output().mission.reason;
  const Vec2 waiting = sim.people().at(0);
  EXPECT_NEAR(waiting.x, 0.0, 1e-9);
  // Stopped at the robot's right side: within a step of touching it, not through it.
  const double touch = -(sim.config().robot.width / 2 + 0.2);
  EXPECT_LT(waiting.y, touch);
  EXPECT_GT(waiting.y, touch - 0.05);
  for (int k = 0; k < 30; ++k) sim.step({5.0, 5.0});  // ~1.5 m ahead, out of the way
  for (int k = 0; k < 30; ++k) sim.step({0.0, 0.0});
  EXPECT_FALSE(sim.output().mission.done) << sim.output().mission.reason;
  EXPECT_GT(sim.people().at(0).y, 0.5);
}

TEST(PeopleYield, OffIsTheClosedFormPath) {
  Simulator sim(crossingWorld(), config(false));
  for (int k = 0; k < 20; ++k) sim.step({5.0, 5.0});
  const Vec2 now = sim.people().at(0), closed = sim.peopleAt(20 * sim.config().control_period)[0];
  EXPECT_EQ(now.x, closed.x);
  EXPECT_EQ(now.y, closed.y);
}

}  // namespace
}  // namespace ekf_dqn_sim
