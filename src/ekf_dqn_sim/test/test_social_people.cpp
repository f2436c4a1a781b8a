// Social-force people (mode: social): they go around what is in their way, do not touch
// each other, see the robot by their attention, and are a function of the seed. Plus the
// contact metrics the mission reports (who hit whom, minimum separation).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ekf_dqn_sim/crowd.h"
#include "ekf_dqn_sim/geometry.h"
#include "test_helpers.h"

namespace ekf_dqn_sim {
namespace {

PersonSpec social(const std::string& name, std::vector<Vec2> path, double speed = 1.2,
                  double attention = 1.0, Route route = Route::kOnce) {
  PersonSpec p;
  p.name = name;
  p.mode = PathMode::kSocial;
  p.speed = speed;
  p.path = std::move(path);
  p.social.route = route;
  p.social.attention = attention;
  return p;
}

double dist(const Vec2& a, const Vec2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

constexpr int kTicks = 300;  // 30 s at the default 0.1 s tick

TEST(SocialPeople, WalkAroundABoxInTheirWay) {
  WorldConfig w = test::openWorld();
  w.boxes.push_back(test::box("crate", 0.0, 8.0, 1.0, 1.0));
  w.people.push_back(social("walker", {{-4.0, 8.0}, {4.0, 8.0}}));
  Simulator sim(w, SimConfig{});
  double closest = 1e9, max_offset = 0.0;
  for (int k = 0; k < kTicks; ++k) {
    sim.step({0.0, 0.0});
    const Vec2 at = sim.people()[0];
    closest = std::min(closest, circleBoxDistance(at, w.boxes.back()));
    max_offset = std::max(max_offset, std::abs(at.y - 8.0));
  }
  EXPECT_GE(closest, 0.2) << "the person's body entered the crate";
  EXPECT_GT(max_offset, 0.5) << "went through, not around";
  EXPECT_LT(dist(sim.people()[0], {4.0, 8.0}), 0.3) << "never got past the crate";
}

TEST(SocialPeople, TwoPeopleCrossingNeverTouch) {
  for (const bool head_on : {true, false}) {
    WorldConfig w = test::openWorld();
    w.people.push_back(social("a", {{-4.0, 8.0}, {4.0, 8.0}}));
    w.people.push_back(head_on ? social("b", {{4.0, 8.0}, {-4.0, 8.0}})
                               : social("b", {{0.0, 4.0}, {0.0, 12.0}}, 1.0));
    Simulator sim(w, SimConfig{});
    double closest = 1e9;
    for (int k = 0; k < kTicks; ++k) {
      sim.step({0.0, 0.0});
      closest = std::min(closest, dist(sim.people()[0], sim.people()[1]));
    }
    EXPECT_GT(closest, 0.4) << (head_on ? "head-on" : "crossing") << ": they touched";
    EXPECT_LT(dist(sim.people()[0], {4.0, 8.0}), 0.3) << (head_on ? "head-on" : "crossing");
  }
}

// A walker whose straight line runs through the robot standing at the origin.
WorldConfig throughTheRobot(double attention, double speed) {
  WorldConfig w = test::openWorld();
  w.people.push_back(social("walker", {{-4.0, 0.0}, {4.0, 0.0}}, speed, attention));
  return w;
}

TEST(SocialPeople, AttentiveWalkerStepsAroundAStandingRobot) {
  for (const double speed : {0.5, 1.4}) {
    Simulator sim(throughTheRobot(1.0, speed), SimConfig{});
    for (int k = 0; k < kTicks && !sim.output().mission.done; ++k) sim.step({0.0, 0.0});
    EXPECT_FALSE(sim.output().mission.hit_person) << speed << " m/s: walked into the robot";
    EXPECT_LT(dist(sim.people()[0], {4.0, 0.0}), 0.3) << speed << " m/s: did not get past";
    EXPECT_GT(sim.output().mission.min_person_separation, 0.0);
  }
}

TEST(SocialPeople, BlindWalkerWalksIntoAStandingRobot) {
  Simulator sim(throughTheRobot(0.0, 1.0), SimConfig{});
  for (int k = 0; k < kTicks && !sim.output().mission.done; ++k) sim.step({0.0, 0.0});
  const MissionState& m = sim.output().mission;
  ASSERT_TRUE(m.hit_person) << m.reason;
  EXPECT_EQ(m.termination, Termination::kPerson);
  EXPECT_FALSE(m.robot_caused_contact) << "the robot stood still";
  EXPECT_NEAR(m.contact_speed, 0.0, 1e-9);
  EXPECT_NEAR(m.min_person_separation, 0.0, 1e-6);
}

TEST(SocialPeople, RobotDrivingIntoAPersonCausesTheContact) {
  WorldConfig w = test::openWorld();
  PersonSpec p;
  p.name = "standing";
  p.path = {{2.0, 0.0}};
  w.people.push_back(p);
  Simulator sim(w, SimConfig{});
  for (int k = 0; k < 100 && !sim.output().mission.done; ++k) sim.step({5.0, 5.0});
  const MissionState& m = sim.output().mission;
  ASSERT_TRUE(m.hit_person) << m.reason;
  EXPECT_TRUE(m.robot_caused_contact);
  // Straight ahead at 5 rad/s x 0.0975 m.
  EXPECT_NEAR(m.contact_speed, 5.0 * sim.config().robot.wheel_radius, 1e-6);
}

TEST(SocialPeople, MinimumSeparationIsTheClosestPass) {
  WorldConfig w = test::openWorld();
  PersonSpec p;
  p.name = "passer";
  p.speed = 1.0;
  p.mode = PathMode::kLoop;
  p.path = {{-3.0, 1.0}, {3.0, 1.0}};
  w.people.push_back(p);
  SimConfig c;
  Simulator sim(w, c);
  for (int k = 0; k < 40; ++k) sim.step({0.0, 0.0});
  EXPECT_NEAR(sim.output().mission.min_person_separation, 1.0 - c.robot.width / 2 - p.radius, 1e-9);
  Simulator empty(test::openWorld(), c);
  empty.step({0.0, 0.0});
  EXPECT_EQ(empty.output().mission.min_person_separation, -1.0);
}

WorldConfig randomCrowd() {
  WorldConfig w = test::openWorld();
  const std::vector<Vec2> goals = {{-6, 6}, {6, 6}, {6, -6}, {-6, -6}, {0, 8}, {0, -8}};
  for (int i = 0; i < 6; ++i) {
    std::vector<Vec2> path = goals;
    std::rotate(path.begin(), path.begin() + i, path.end());
    w.people.push_back(
        social("p" + std::to_string(i), path, 0.8 + 0.1 * i, i % 2 ? 0.2 : 1.0, Route::kRandom));
  }
  return w;
}

std::vector<Vec2> walk(Simulator& sim, uint64_t seed) {
  sim.reset(seed);
  std::vector<Vec2> trace;
  for (int k = 0; k < 200 && !sim.output().mission.done; ++k) {
    sim.step({1.0, 1.2});
    trace.insert(trace.end(), sim.people().begin(), sim.people().end());
  }
  return trace;
}

TEST(SocialPeople, SameSeedSameTrajectories) {
  Simulator a(randomCrowd(), SimConfig{}), b(randomCrowd(), SimConfig{});
  const auto first = walk(a, 7), again = walk(b, 7), other = walk(a, 8);
  ASSERT_EQ(first.size(), again.size());
  for (size_t i = 0; i < first.size(); ++i) {
    ASSERT_EQ(first[i].x, again[i].x) << i;
    ASSERT_EQ(first[i].y, again[i].y) << i;
  }
  bool differs = other.size() != first.size();
  for (size_t i = 0; !differs && i < first.size(); ++i)
    differs = first[i].x != other[i].x || first[i].y != other[i].y;
  EXPECT_TRUE(differs) << "random routes ignore the seed";
}

TEST(SocialPeople, WaitAtEachWaypointAndStartOnTrigger) {
  WorldConfig w = test::openWorld();
  PersonSpec p = social("waiter", {{-2.0, 8.0}, {2.0, 8.0}});
  p.social.wait = 5.0;
  w.people.push_back(p);
  PersonSpec hidden = social("hidden", {{3.0, 0.0}, {3.0, 4.0}});
  hidden.social.trigger_distance = 1.5;
  w.people.push_back(hidden);
  Simulator sim(w, SimConfig{});
  for (int k = 0; k < 45; ++k) sim.step({0.0, 0.0});  // 4.5 s: both still stand
  EXPECT_NEAR(sim.people()[0].x, -2.0, 1e-6);
  EXPECT_NEAR(sim.people()[1].y, 0.0, 1e-6);
  for (int k = 0; k < 20; ++k) sim.step({0.0, 0.0});
  EXPECT_GT(sim.people()[0].x, -1.8) << "still waiting after 6.5 s";
  EXPECT_NEAR(sim.people()[1].y, 0.0, 1e-6) << "walked before the robot came near";
  // Drive toward it until within 1.5 m of its centre, then stop.
  while (dist({sim.output().truth.x, sim.output().truth.y}, sim.people()[1]) > 1.45)
    sim.step({5.0, 5.0});
  for (int k = 0; k < 10; ++k) sim.step({0.0, 0.0});
  EXPECT_GT(sim.people()[1].y, 0.3) << "the trigger did not start the walk";
}

TEST(SocialPeople, StayOutOfWallsWhenPushed) {
  // Six people funnelled through a 1.6 m door in a wall: crowded, but nobody enters a wall.
  WorldConfig w = test::openWorld();
  w.boxes.push_back(test::box("wall_left", -5.8, 10.0, 10.0, 0.2));
  w.boxes.push_back(test::box("wall_right", 5.8, 10.0, 10.0, 0.2));
  for (int i = 0; i < 6; ++i)
    w.people.push_back(social("p" + std::to_string(i), {{-3.0 + 1.2 * i, 7.0}, {0.0, 14.0}}));
  Simulator sim(w, SimConfig{});
  double deepest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kTicks; ++k) {
    sim.step({0.0, 0.0});
    for (size_t i = 0; i < w.people.size(); ++i)
      for (const auto& b : w.boxes)
        deepest = std::min(deepest, circleBoxDistance(sim.people()[i], b) - 0.2);
  }
  EXPECT_GE(deepest, -1e-6);
  int through = 0;
  for (const auto& at : sim.people()) through += at.y > 10.5;
  EXPECT_EQ(through, 6) << "not everybody got through the door";
}

TEST(SocialPeople, ARefusedRandomStartNamesTheWorldAndTheField) {
  WorldConfig w = test::openWorld();
  w.source = "blocked.yaml";
  w.start.random_xy = 0.05;
  Simulator sim(w, SimConfig{});
  PersonSpec p;
  p.name = "on_the_start";
  p.path = {{0.0, 0.0}};
  w.people.push_back(p);
  Simulator blocked(w, SimConfig{});
  const ResetResult r = blocked.reset(3, true);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("blocked.yaml"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("start.random_xy"), std::string::npos) << r.message;
  EXPECT_TRUE(sim.reset(3, true).ok);
}

}  // namespace
}  // namespace ekf_dqn_sim
