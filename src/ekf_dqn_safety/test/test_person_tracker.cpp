#include <gtest/gtest.h>

#include <cmath>

#include "ekf_dqn_safety/person_tracker.h"

using namespace ekf_dqn_safety;

namespace {
PersonPoint at(double x, double y) {
  PersonPoint p;
  p.x = x;
  p.y = y;
  return p;
}
}  // namespace

TEST(PersonTracker, EstimatesAWalkersVelocity) {
  PersonTracker tr{TrackerConfig{}};
  const Pose2 still;
  for (int k = 0; k <= 20; ++k)  // 0.8 m/s to the robot's right, seen every 0.1 s
    tr.update(0.1 * k, still, {at(2.0, 1.0 - 0.08 * k)}, {}, {});
  ASSERT_EQ(tr.tracks().size(), 1u);
  const Obstacle o = tr.around(still).front();
  EXPECT_EQ(o.kind, ObstacleKind::kPerson);
  EXPECT_NEAR(o.vx, 0.0, 0.05);
  EXPECT_NEAR(o.vy, -0.8, 0.05);
  EXPECT_NEAR(o.y, 1.0 - 1.6, 0.05);
}

TEST(PersonTracker, AStandingPersonStaysStillWhileTheRobotDrives) {
  PersonTracker tr{TrackerConfig{}};
  Pose2 pose;
  const Twist2D cmd{0.3, 0.2};
  for (int k = 0; k <= 20; ++k) {
    // The person stands at (3, 1) on the ground; the robot sees them in base_link.
    const double dx = 3.0 - pose.x, dy = 1.0 - pose.y;
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    tr.update(0.1 * k, pose, {at(c * dx + s * dy, -s * dx + c * dy)}, {}, {});
    pose = integrate(pose, cmd, 0.1);
  }
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_NEAR(tr.tracks()[0].state(2), 0.0, 0.02);
  EXPECT_NEAR(tr.tracks()[0].state(3), 0.0, 0.02);
}

TEST(PersonTracker, APersonWhoLeavesTheViewIsPredictedAndPickedUpBySonar) {
  PersonTracker tr{TrackerConfig{}};
  const Pose2 still;
  for (int k = 0; k <= 10; ++k) tr.update(0.1 * k, still, {at(1.0, 0.3 + 0.1 * k)}, {}, {});
  // Out of the camera's view now; a side sonar returns them where they walked to.
  for (int k = 11; k <= 15; ++k) tr.update(0.1 * k, still, {}, {}, {});
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_NEAR(tr.around(still)[0].y, 1.8, 0.1);
  tr.update(1.6, still, {}, {at(1.0, 1.9)}, {});
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_EQ(tr.tracks()[0].kind, ObstacleKind::kPerson);  // still that person
}

TEST(PersonTracker, UnlabelledSonarReturnsStartUnknownTracksThatExpire) {
  TrackerConfig c;
  c.timeout = 0.5;
  PersonTracker tr{c};
  const Pose2 still;
  tr.update(0.0, still, {}, {at(-0.5, 0.0), at(0.0, -0.6)}, {at(1.5, 0.0)});
  ASSERT_EQ(tr.tracks().size(), 2u);  // the in-view return labels nothing by itself
  for (const auto& t : tr.tracks()) EXPECT_EQ(t.kind, ObstacleKind::kUnknown);
  tr.update(0.6, still, {}, {}, {});
  EXPECT_TRUE(tr.tracks().empty());
}

TEST(PersonTracker, ASonarReturnFromBehindAPersonDoesNotMoveThem) {
  PersonTracker tr{TrackerConfig{}};
  const Pose2 still;
  // The camera sees a person 1 m ahead; the sonar beam in view passes beside them and
  // echoes off the wall 0.5 m behind, inside the association gate.
  for (int k = 0; k < 5; ++k) tr.update(0.5 * k, still, {at(1.0, 0.0)}, {}, {at(1.5, 0.25)});
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_NEAR(tr.around(still)[0].x, 1.0, 0.05);
  // A return from the person's near side, as the sonar gives it, does refine them.
  tr.update(2.5, still, {at(1.0, 0.0)}, {}, {at(0.9, 0.0)});
  EXPECT_LT(tr.around(still)[0].x, 0.97);
}

TEST(PersonTracker, ADetectionOlderThanTheTracksDoesNotTurnTheirTimeBack) {
  PersonTracker tr{TrackerConfig{}};  // tracks live 1 s without a detection
  const Pose2 still;
  tr.update(1.0, still, {at(2.0, 0.0)}, {}, {});
  tr.update(0.95, still, {at(2.0, 0.0)}, {}, {});  // a frame that came after a later scan
  tr.update(1.98, still, {}, {}, {});
  EXPECT_EQ(tr.tracks().size(), 1u);  // seen at 1.0, so not expired before 2.0
  tr.update(2.05, still, {}, {}, {});
  EXPECT_TRUE(tr.tracks().empty());
}

TEST(PersonTracker, ALateCommandAsksForTheTracksAndClearsNothing) {
  PersonTracker tr{TrackerConfig{}};
  const Pose2 still;
  tr.update(10.0, still, {at(1.0, 0.0)}, {}, {});
  tr.update(10.5, still, {at(1.0, 0.0)}, {}, {});
  tr.update(8.9, still, {}, {}, {});  // a command stamped with the observation it acted on
  EXPECT_EQ(tr.tracks().size(), 1u);
}

TEST(PersonTracker, ALateDetectionIsCarriedAlongTheWalkersWay) {
  PersonTracker tr{TrackerConfig{}};
  const Pose2 still;
  for (int k = 0; k <= 10; ++k) tr.update(0.1 * k, still, {at(3.0 - 0.1 * k, 0.0)}, {}, {});
  // A frame of 0.8 s, still in inference when the scan of 1.0 s went in: the walker was at
  // 2.2 m then, and is at 2.0 m now.
  tr.update(0.8, still, {at(2.2, 0.0)}, {}, {});
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_NEAR(tr.around(still)[0].x, 2.0, 0.03);
  // It was seen at 1.0 s, not at 0.8 s: it lives until 2.0 s.
  tr.update(1.95, still, {}, {}, {});
  EXPECT_EQ(tr.tracks().size(), 1u);
}

TEST(PersonTracker, AClockThatJumpsBackClearsTheTracks) {
  PersonTracker tr{TrackerConfig{}};
  const Pose2 still;
  tr.update(100.0, still, {at(1.0, 0.0)}, {}, {});
  // A simulator restarted, a bag played again: the next scan comes from the new time.
  tr.update(5.0, still, {}, {at(0.0, -1.0)}, {});
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_EQ(tr.tracks()[0].kind, ObstacleKind::kUnknown);  // the person of t = 100 is gone
  tr.update(50.0, still, {}, {}, {});
  EXPECT_TRUE(tr.tracks().empty());
}

TEST(PersonTracker, BadConfigurationIsRefused) {
  TrackerConfig c;
  c.gate = 0.0;
  EXPECT_THROW(PersonTracker{c}, std::invalid_argument);
}
