#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ekf_dqn_safety/ssm.h"

using namespace ekf_dqn_safety;

namespace {

// The paper's "forward" action: both wheels at 3 rad/s, 0.29 m/s.
const Twist2D kForward{0.2925, 0.0};

Obstacle person(double x, double y, double vx = 0.0, double vy = 0.0, int id = 1) {
  Obstacle o;
  o.x = x;
  o.y = y;
  o.vx = vx;
  o.vy = vy;
  o.kind = ObstacleKind::kPerson;
  o.id = id;
  return o;
}

}  // namespace

TEST(Ssm, NothingAroundPassesTheCommand) {
  const SsmDecision d = decide(kForward, {}, SsmConfig{});
  EXPECT_EQ(d.command.v, kForward.v);
  EXPECT_EQ(d.scale, 1.0);
  EXPECT_EQ(d.reason, "clear");
}

TEST(Ssm, AFarPersonDoesNotSlowTheRobot) {
  const SsmDecision d = decide(kForward, {person(4.0, 0.0, 0.5, 0.0)}, SsmConfig{});
  EXPECT_EQ(d.scale, 1.0);
}

TEST(Ssm, ClosingPersonLimitsMoreThanTheSamePersonWalkingAway) {
  const SsmConfig c;
  // 0.95 m ahead of base_link: 0.72 m from the front bumper.
  const SsmDecision closing = decide(kForward, {person(0.95, 0.0, -1.2, 0.0)}, c);
  const SsmDecision leaving = decide(kForward, {person(0.95, 0.0, 1.2, 0.0)}, c);
  EXPECT_LT(closing.scale, leaving.scale);
  EXPECT_LT(closing.scale, 1.0);
  EXPECT_EQ(leaving.scale, 1.0);
  EXPECT_EQ(closing.limiting, 1);
  EXPECT_NE(closing.reason.find("person 1"), std::string::npos) << closing.reason;
}

TEST(Ssm, APersonWhoseTrackSaysTheyLeaveMayBeStandingInThePath) {
  // A person stands ahead of the bumper; their track's velocity, made of a point that moved
  // across them while the robot swung (safety_brake.test's node), says they walk off to
  // the left at 0.55 m/s.
  SsmConfig c;
  c.reaction_time = 0.5;
  for (const double approach : {0.5, 0.0}) {
    c.person_approach_speed = approach;
    // With an assumed approach speed they matter from farther away.
    const double ahead = approach > 0.0 ? 0.98 : 0.65;
    const std::vector<Obstacle> seen{person(ahead, 0.15, 0.24, 0.53)};
    c.standing_hypothesis = false;
    const SsmDecision trusted = decide(kForward, seen, c);
    c.standing_hypothesis = true;
    const SsmDecision both = decide(kForward, seen, c);
    EXPECT_LT(both.scale, trusted.scale) << "approach " << approach;
    EXPECT_GE(predictedSeparation(both.command, person(ahead, 0.15), c), c.person_separation)
        << "approach " << approach;
  }
  // Someone far enough ahead is no reason to slow, standing or walking.
  EXPECT_EQ(decide(kForward, {person(2.5, 0.0, 0.8, 0.0)}, c).scale, 1.0);
}

TEST(Ssm, ApproachSlowsDownBeforeItStops) {
  const SsmConfig c;
  double last = 1.0;
  bool slowed = false;
  // A person standing ahead, the robot closer and closer: the limit falls smoothly to 0.
  for (double x = 1.2; x > 0.3; x -= 0.02) {
    const double s = decide(kForward, {person(x, 0.0)}, c).scale;
    EXPECT_LE(s, last + 1e-12) << "at " << x;
    slowed = slowed || (s > 0.0 && s < 1.0);
    last = s;
  }
  EXPECT_TRUE(slowed);
  EXPECT_EQ(last, 0.0);
}

TEST(Ssm, PersonBehindDoesNotSlowTheRobotDrivingForward) {
  // Right behind the rear bumper and walking after the robot faster than it drives.
  const SsmDecision d = decide(kForward, {person(-0.35, 0.0, 1.0, 0.0)}, SsmConfig{});
  EXPECT_EQ(d.scale, 1.0);
  EXPECT_EQ(d.command.v, kForward.v);
}

TEST(Ssm, TurningAwayIsAllowedDrivingTowardIsNot) {
  SsmConfig c;
  const Obstacle left = person(0.2, 0.42);  // beside the front left corner, 0.23 m off
  // Toward: forward and left into them.
  const SsmDecision toward = decide({0.2925, 1.0}, {left}, c);
  EXPECT_LT(toward.scale, 1.0);
  // Away: a right turn in place swings the body away from them.
  const SsmDecision away = decide({0.0, -1.0}, {left}, c);
  EXPECT_EQ(away.scale, 1.0);
  EXPECT_EQ(away.command.omega, -1.0);
}

TEST(Ssm, StoppedForwardMayStillTurnInPlace) {
  // A person straight ahead inside the protective distance: no forward motion, but the
  // learner's turn is kept when turning does not bring the body closer.
  const SsmDecision d = decide({0.2, -0.8}, {person(0.40, 0.0)}, SsmConfig{});
  EXPECT_EQ(d.scale, 0.0);
  EXPECT_EQ(d.command.v, 0.0);
  EXPECT_EQ(d.command.omega, -0.8);
  EXPECT_NE(d.reason.find("turning in place"), std::string::npos) << d.reason;
}

TEST(Ssm, UnknownSonarReturnInsideTheDistanceStopsMotionTowardIt) {
  Obstacle o = person(0.0, -0.30);  // 0.11 m right of the body, from a side sonar
  o.kind = ObstacleKind::kUnknown;
  o.id = 7;
  const SsmConfig c;
  // Turning right sweeps the body into it: refused.
  const SsmDecision into = decide({0.1, -1.5}, {o}, c);
  EXPECT_EQ(into.command.v, 0.0);
  EXPECT_GE(into.command.omega, 0.0);
  EXPECT_NE(into.reason.find("sonar return 7"), std::string::npos) << into.reason;
  // Driving straight past it is not (a left turn is: it swings the rear right corner out).
  EXPECT_EQ(decide(kForward, {o}, c).scale, 1.0);
  EXPECT_LT(decide({0.2925, 0.5}, {o}, c).scale, 1.0);
}

TEST(Ssm, BacksAwayFromSomeoneClosingInWhenAllowed) {
  SsmConfig c;
  c.back_away_speed = 0.3;
  const SsmDecision d = decide(kForward, {person(0.5, 0.0, -0.4, 0.0)}, c);
  EXPECT_LT(d.command.v, 0.0);
  EXPECT_NE(d.reason.find("backing away"), std::string::npos) << d.reason;
  // Not into something behind.
  Obstacle wall = person(-0.30, 0.0);
  wall.kind = ObstacleKind::kUnknown;
  wall.id = 2;
  EXPECT_EQ(decide(kForward, {person(0.5, 0.0, -0.4, 0.0), wall}, c).command.v, 0.0);
}

TEST(Ssm, TurnsAwayFromSomeoneStandingWhenTheCommandAndItsTurnAreRefused) {
  // The scenario suite's deadlock: the robot stands within the protective distance of
  // someone standing still at its front right, and the learner's command is straight on
  // (no turn of its own to keep), which would bring the front right corner closer.
  const Obstacle standing = person(0.35, -0.33);
  const Twist2D wanted = kForward;
  SsmConfig c;
  c.turn_away_speed = 0.0;
  const SsmDecision stop = decide(wanted, {standing}, c);
  EXPECT_EQ(stop.command.v, 0.0);
  EXPECT_EQ(stop.command.omega, 0.0);
  EXPECT_NE(stop.reason.find("stopped for person 1"), std::string::npos) << stop.reason;
  c.turn_away_speed = 0.5;
  const SsmDecision turn = decide(wanted, {standing}, c);
  EXPECT_EQ(turn.command.v, 0.0);
  EXPECT_EQ(turn.command.omega, 0.5);  // left, away from the right
  EXPECT_NE(turn.reason.find("turning away from person 1"), std::string::npos) << turn.reason;
  // Someone on the right turns the robot left, on the left right.
  EXPECT_EQ(decide(wanted, {person(0.35, 0.33)}, c).command.omega, -0.5);
  // The learner's own turn, when it is allowed, comes first.
  const SsmDecision own = decide({0.12, -0.15}, {standing}, c);
  EXPECT_EQ(own.command.v, 0.0);
  EXPECT_EQ(own.command.omega, -0.15);
  EXPECT_NE(own.reason.find("turning in place"), std::string::npos) << own.reason;
  // Not when either turn would sweep the robot's body closer to something: here the left
  // side toward a return beside it, or the front right corner toward the person.
  Obstacle left = person(0.10, 0.30);
  left.kind = ObstacleKind::kUnknown;
  left.id = 2;
  const SsmDecision held = decide(wanted, {standing, left}, c);
  EXPECT_EQ(held.command.v, 0.0);
  EXPECT_EQ(held.command.omega, 0.0);
}

TEST(Ssm, TurningAwayNeverBringsSomeoneStandingCloser) {
  // The node repeats its own turn on every tick, so over many 0.1 s ticks (the reaction time
  // of the default config) the separation from someone standing still, anywhere in front of
  // the robot and inside the protective distance, may not shrink at all.
  const SsmConfig c;
  int turned = 0;
  for (int i = 0; i <= 6; ++i) {
    for (int j = -9; j <= 9; ++j) {
      Obstacle o = person(0.20 + 0.05 * i, 0.05 * j);
      double before = separationNow(o, c);
      if (before <= 0.0 || before >= c.person_separation) continue;
      for (int tick = 0; tick < 40; ++tick) {
        const SsmDecision d = decide(kForward, {o}, c);
        if (d.command.v != 0.0 || d.command.omega == 0.0) break;
        ++turned;
        // The robot turns by omega * 0.1 s; a standing person turns the other way in base_link.
        const double a = -d.command.omega * c.reaction_time;
        o = person(o.x * std::cos(a) - o.y * std::sin(a), o.x * std::sin(a) + o.y * std::cos(a));
        const double now = separationNow(o, c);
        EXPECT_GE(now, before - 1e-9)
            << "person at " << 0.20 + 0.05 * i << ", " << 0.05 * j << ", tick " << tick;
        before = now;
      }
    }
  }
  EXPECT_GT(turned, 20);  // it did turn, in many of those places
}

TEST(Ssm, EscapeDrivesOnWhenThatLeavesMoreRoomThanStopping) {
  // Lockstep's reaction time: a command holds for the 0.5 s control tick. A walker comes
  // down the robot's right side at 1 m/s toward its rear, drifting in at 0.3 m/s: every
  // speed forward is closer to them at some instant than standing would be, yet standing
  // leaves them less room overall.
  SsmConfig c;
  c.reaction_time = 0.5;
  const Obstacle walker = person(0.30, -0.45, -1.0, 0.3);
  const SsmDecision stop = decide(kForward, {walker}, c);
  EXPECT_EQ(stop.command.v, 0.0);
  EXPECT_NE(stop.reason.find("stopped"), std::string::npos) << stop.reason;
  c.escape = true;
  const SsmDecision on = decide(kForward, {walker}, c);
  EXPECT_GT(on.command.v, 0.0);
  EXPECT_NE(on.reason.find("driving on"), std::string::npos) << on.reason;
  EXPECT_EQ(on.limiting, 1);
  // Never into someone: a person standing straight ahead inside the distance still stops it.
  const SsmDecision ahead = decide(kForward, {person(0.45, 0.0)}, c);
  EXPECT_EQ(ahead.command.v, 0.0);
}

TEST(Ssm, LookAheadWaitsForAWalkerAboutToCrossTheRoute) {
  // 0.8 m ahead and 1 m to the right, walking across the route at 0.5 m/s: standing, the
  // robot lets them pass 0.57 m ahead of its bumper; driving on, it meets them in 2 s.
  SsmConfig c;
  const Obstacle walker = person(0.8, -1.0, 0.0, 0.5);
  EXPECT_EQ(decide(kForward, {walker}, c).scale, 1.0);  // nothing within the protective time
  c.lookahead = 2.5;
  const SsmDecision d = decide(kForward, {walker}, c);
  EXPECT_LT(d.scale, 1.0);
  EXPECT_EQ(d.limiting, 1);
  // The same walker going away from the route does not slow it.
  EXPECT_EQ(decide(kForward, {person(0.8, -1.0, 0.0, -0.5)}, c).scale, 1.0);
  c.lookahead = -1.0;
  EXPECT_THROW(checkSsmConfig(c), std::invalid_argument);
}

TEST(Ssm, PredictedSeparationFollowsBothMotions) {
  const SsmConfig c;
  // Standing still, a person 1 m ahead of the bumper walking in at 1 m/s for 0.1 s.
  EXPECT_NEAR(predictedSeparation({}, person(1.2275, 0.0, -1.0, 0.0), c), 0.9, 1e-9);
  // Driving at 0.29 m/s toward a standing one: reaction 0.1 s + braking 0.585 s,
  // 0.029 + 0.0856 m of travel.
  const double travel = 0.2925 * 0.1 + 0.2925 * 0.2925 / (2 * c.decel);
  EXPECT_NEAR(predictedSeparation(kForward, person(1.2275, 0.0), c), 1.0 - travel, 2e-3);
}

TEST(Ssm, ConfigurationIsChecked) {
  SsmConfig c;
  c.decel = 0.0;
  EXPECT_THROW(checkSsmConfig(c), std::invalid_argument);
  c = SsmConfig{};
  c.speed_steps = 0;
  EXPECT_THROW(checkSsmConfig(c), std::invalid_argument);
  c = SsmConfig{};
  c.turn_away_speed = -0.5;
  EXPECT_THROW(checkSsmConfig(c), std::invalid_argument);
  c.turn_away_speed = 3.5;
  EXPECT_THROW(checkSsmConfig(c), std::invalid_argument);
  c = SsmConfig{};
  c.turn_away_after = -1.0;
  EXPECT_THROW(checkSsmConfig(c), std::invalid_argument);
  c = SsmConfig{};
  c.decel = 1e-9;  // a stop from walking speed predicted over years
  EXPECT_THROW(checkSsmConfig(c), std::invalid_argument);
  EXPECT_NO_THROW(checkSsmConfig(SsmConfig{}));
}

TEST(Ssm, BackingAwayIsJudgedUntilItHasBraked) {
  // A walker closes in at 0.8 m/s 0.3 m ahead of the bumper; something stands 0.25 m
  // behind. The learner's creep is refused; it would have braked in 0.14 s, the reverse at
  // 0.5 m/s takes 1.1 s, 0.3 m of travel: judged over the creep's window, it looked clear
  // of what is behind (0.07 m).
  Obstacle behind = person(-0.4775, 0.0);
  behind.kind = ObstacleKind::kUnknown;
  behind.id = 2;
  SsmConfig c;
  c.turn_away_speed = 0.0;
  c.back_away_speed = 0.5;
  const SsmDecision d = decide({0.02, 0.0}, {person(0.5275, 0.0, -0.8, 0.0), behind}, c);
  EXPECT_EQ(d.scale, 0.0) << d.reason;
  EXPECT_GE(d.command.v, 0.0) << d.reason;
  // With nothing behind it does back away.
  EXPECT_LT(decide({0.02, 0.0}, {person(0.5275, 0.0, -0.8, 0.0)}, c).command.v, 0.0);
}

TEST(Ssm, ACommandTooFastToPredictIsRefusedAndFastOnesAreNotPassedThrough) {
  const Obstacle ahead = person(0.5, 0.0);
  // 20 m/s: 40 s to brake at 0.5 m/s^2.
  const SsmDecision absurd = decide({20.0, 0.0}, {ahead}, SsmConfig{});
  EXPECT_EQ(absurd.scale, 0.0);
  EXPECT_EQ(absurd.command.v, 0.0);
  // 20 m/s with a hard brake (1 s): predicted poses 0.05 s apart would jump 1 m, past the
  // person and their protective distance between two of them.
  SsmConfig c;
  c.decel = 20.0;
  const SsmDecision fast = decide({20.0, 0.0}, {ahead}, c);
  EXPECT_LT(fast.scale, 1.0);
  SsmConfig fine = c;  // checked with poses 1 ms apart
  fine.time_step = 0.001;
  EXPECT_GE(predictedSeparation(fast.command, ahead, fine), c.person_separation - 0.01);
}

TEST(Ssm, ABlankViewRefusesDrivingOnButLetsTheRobotTurnAway) {
  // The camera measured nothing (a wall or a person nearer than its 0.5 m fills the view):
  // no forward speed is allowed even with nothing tracked, but a turn is, so the robot is not
  // held facing the wall until the episode ends.
  SsmConfig c;
  const SsmDecision alone = decide(kForward, {}, c, true);
  EXPECT_EQ(alone.command.v, 0.0);
  EXPECT_NE(alone.command.omega, 0.0);
  EXPECT_EQ(alone.limiting, -1);
  EXPECT_EQ(alone.reason, "turning away from the blank view ahead");
  // With a sonar return just ahead of the front left, the turn goes the way that leaves it
  // more room: left, which swings that part of the bumper back.
  Obstacle wall = person(0.30, 0.12);
  wall.kind = ObstacleKind::kUnknown;
  wall.id = 4;
  const SsmDecision turn = decide(kForward, {wall}, c, true);
  EXPECT_EQ(turn.command.v, 0.0);
  EXPECT_EQ(std::abs(turn.command.omega), c.turn_away_speed);
  EXPECT_GT(predictedSeparation(turn.command, wall, c),
            predictedSeparation({0.0, -turn.command.omega}, wall, c));
  // The learner's own turn comes first, judged on the sonar.
  const SsmDecision own = decide({0.2, -0.3}, {wall}, c, true);
  EXPECT_EQ(own.command.v, 0.0);
  EXPECT_EQ(own.command.omega, -0.3);
  EXPECT_EQ(own.reason, "turning in place, away from the blank view ahead");
  // Backing and turning in place are the learner's to ask for, as without a blank view.
  EXPECT_EQ(decide({-0.1, 0.0}, {}, c, true).scale, 1.0);
  EXPECT_EQ(decide({0.0, 0.4}, {}, c, true).scale, 1.0);
  // Without turn_away_speed it stops, as the fail-safe did.
  c.turn_away_speed = 0.0;
  const SsmDecision stop = decide(kForward, {}, c, true);
  EXPECT_EQ(stop.command.v, 0.0);
  EXPECT_EQ(stop.command.omega, 0.0);
  EXPECT_EQ(stop.reason, "stopped for the blank view ahead");
  // escape never drives on into it either, not even from someone closing in from behind,
  // whom driving on would leave more room (and who does not slow a forward command).
  c.escape = true;
  const Obstacle chaser = person(-0.45, 0.0, 0.4, 0.0);
  EXPECT_EQ(decide(kForward, {chaser}, c).scale, 1.0);
  EXPECT_EQ(decide(kForward, {}, c, true).command.v, 0.0);
  EXPECT_EQ(decide(kForward, {wall}, c, true).command.v, 0.0);
  EXPECT_EQ(decide(kForward, {chaser}, c, true).command.v, 0.0);
}

TEST(Ssm, ABlankViewTurnsOnlyWhereTheSonarLetsIt) {
  // Returns close on both front corners: turning either way sweeps a corner toward one of
  // them, so the robot stands.
  Obstacle left = person(0.24, 0.21), right = person(0.24, -0.21);
  left.kind = right.kind = ObstacleKind::kUnknown;
  left.id = 1;
  right.id = 2;
  const SsmDecision d = decide(kForward, {left, right}, SsmConfig{}, true);
  EXPECT_EQ(d.command.v, 0.0);
  EXPECT_EQ(d.command.omega, 0.0);
  EXPECT_EQ(d.reason, "stopped for the blank view ahead");
}

TEST(Ssm, HeldLongEnoughTheNodesTurnReplacesALearnerThatDithers) {
  // The report seeds' deadlock: someone stands at the front right within the protective
  // distance, and the policy asks by turns for forward-left and forward-right. Each speed is
  // refused, each turn in place is allowed, and the robot dithers where it is.
  const Obstacle standing = person(0.35, -0.33);
  const Twist2D left{0.122, 0.147}, right{0.122, -0.147};
  SsmConfig c;
  SsmMemory memory;
  for (int k = 0; k < 6; ++k) {
    const SsmDecision d = decideInTurn(0.5 * k, k % 2 ? right : left, {standing}, c, false, memory);
    EXPECT_EQ(d.command.omega, k % 2 ? -0.147 : 0.147) << k;  // the learner's own turns
  }
  // With turn_away_after 1 s the third refused tick is the node's: its turn, one way, on
  // every tick after, whichever way the learner asks.
  c.turn_away_after = 1.0;
  memory = SsmMemory{};
  std::vector<double> turns;
  for (int k = 0; k < 8; ++k) {
    const SsmDecision d = decideInTurn(0.5 * k, k % 2 ? right : left, {standing}, c, false, memory);
    EXPECT_EQ(d.command.v, 0.0);
    turns.push_back(d.command.omega);
    if (k >= 2) {
      EXPECT_TRUE(d.turned_away) << k;
      EXPECT_NE(d.reason.find("(held)"), std::string::npos) << d.reason;
    }
  }
  EXPECT_EQ(turns[0], 0.147);
  EXPECT_EQ(turns[1], -0.147);
  for (int k = 3; k < 8; ++k) EXPECT_EQ(turns[k], turns[2]) << k;
  EXPECT_EQ(std::abs(turns[2]), c.turn_away_speed);
  // Kept one way: for this walker at the front right both turns are allowed and turning right
  // leaves more room, which a fresh choice takes; held after turning left, it keeps left.
  const Obstacle walker = person(0.32, -0.45, 1.0, 1.0);
  SsmMemory fresh;
  EXPECT_EQ(decideInTurn(0.0, kForward, {walker}, c, false, fresh).command.omega, -0.5);
  SsmMemory kept;
  kept.refused_since = 0.0;
  kept.turn_sign = 1.0;
  EXPECT_EQ(decideInTurn(2.0, kForward, {walker}, c, false, kept).command.omega, 0.5);
  // An allowed speed ends the hold: the next refusal starts a new count.
  const SsmDecision free = decideInTurn(4.0, left, {}, c, false, memory);
  EXPECT_EQ(free.scale, 1.0);
  EXPECT_LT(memory.refused_since, 0.0);
  EXPECT_EQ(decideInTurn(4.5, right, {standing}, c, false, memory).command.omega, -0.147);
  // The node's turn has no slack, the learner's has: with a return close on the left too,
  // the node may turn neither way, and the hold keeps the learner's turn rather than stand.
  Obstacle beside = person(0.10, 0.30);
  beside.kind = ObstacleKind::kUnknown;
  beside.id = 2;
  memory = SsmMemory{};
  memory.refused_since = 0.0;
  const SsmDecision held = decideInTurn(2.0, left, {standing, beside}, c, false, memory);
  EXPECT_EQ(held.command.omega, left.omega);
  EXPECT_EQ(held.command.v, 0.0);
  EXPECT_FALSE(held.turned_away);
  // Without a turn of the learner's it stands.
  const SsmDecision still = decideInTurn(2.5, kForward, {standing, beside}, c, false, memory);
  EXPECT_EQ(still.command.omega, 0.0);
  EXPECT_EQ(still.command.v, 0.0);
}
