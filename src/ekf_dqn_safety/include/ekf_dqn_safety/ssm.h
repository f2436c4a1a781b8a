// Speed and separation monitoring (ROS-free): the largest command, not above the learner's,
// whose predicted motion keeps every tracked person and every unexplained sonar return
// beyond a protective separation distance. The idea follows ISO/TS 15066's speed and
// separation monitoring, S_p = v_h (T_r + T_s) + v_r T_r + S_s + C + Z_d + Z_r: instead of
// adding worst-case terms, the robot's motion (the command for the reaction time T_r, then
// braking at `decel` over T_s) and each person's motion (their tracked velocity) are
// simulated over T_r + T_s, and what is left must stay above C + Z_d + Z_r. Motion that
// keeps the robot no closer to someone than standing still would (turning away, driving
// away from a person behind) is always allowed: a person walking into a standing robot is
// not stopped by stopping it.
#pragma once

#include <string>
#include <vector>

namespace ekf_dqn_safety {

enum class ObstacleKind { kPerson, kUnknown };

// Something to keep away from, in base_link (x forward, y left) now: its nearest surface
// point and its velocity over the ground expressed in base_link axes.
struct Obstacle {
  double x = 0.0, y = 0.0;
  double vx = 0.0, vy = 0.0;  // m/s
  ObstacleKind kind = ObstacleKind::kPerson;
  int id = -1;  // the track's id
};

struct Twist2D {
  double v = 0.0;      // m/s forward
  double omega = 0.0;  // rad/s, left positive
};

struct SsmConfig {
  double reaction_time =
      0.1;             // s, T_r: one control tick holds the command before the next decision
  double decel = 0.5;  // m/s^2, braking the robot can count on (slower than it can brake)
  double person_separation = 0.25;   // m, C + Z_d + Z_r for camera-labelled people
  double unknown_separation = 0.15;  // m, the same for sonar returns no camera person explains
  // m/s: at least this closing speed is assumed for a camera-labelled person (ISO/TS 15066
  // takes 1.6 m/s when nothing is known of the person's motion). 0: a track's own velocity
  // is trusted; on the scenario suite 0.5 and 0.2 held the robot beside standing people
  // until episodes timed out, at no gain in contacts (docs/results/safety_study/study.md).
  double person_approach_speed = 0.0;
  // true: every track that moves is judged twice, walking on at its velocity and standing
  // where it is. A person may stop at any moment, and a velocity estimated from a few noisy
  // points can say that they are leaving the robot's path when they stand in it (the near
  // locator's point moves across a person as the robot turns in front of them).
  // On the study seeds it cut timeouts 19 -> 17 and lost no goal
  // (docs/results/safety_study_default/study.md).
  bool standing_hypothesis = true;
  double slack = 0.02;           // m a motion may come closer than standing still (corner sweep)
  double time_step = 0.05;       // s between predicted poses
  int speed_steps = 20;          // the command is scaled by k / speed_steps, k = speed_steps..0
  double back_away_speed = 0.0;  // m/s; > 0: back away from someone closing in when stopped
  // When every speed of the learner's command is refused: false stops (or turns in place,
  // or backs away); true takes whichever motion leaves the most room to everyone over the
  // protective time (the learner's command at some speed, backing away, turning in place,
  // standing still), moving only when that beats standing by more than `slack`: a blind
  // walker on course for a standing robot is better let pass by driving on.
  bool escape = false;
  // rad/s; > 0: when every speed of the command and its own turn in place are refused (and
  // backing away is off or not worth it), turn in place at this rate, the way that leaves
  // everyone more room, if that brings no one any closer than standing still would. A greedy
  // policy repeats its command while its state stays the same, so a robot held beside someone
  // who stands still would otherwise wait there until the episode ends. `escape` replaces it.
  double turn_away_speed = 0.5;
  // s; > 0 (with turn_away_speed): once every speed of the learner's commands has been
  // refused this long in a row, the node's turn away replaces the learner's own turn in
  // place, kept the way it first went, until some speed is allowed again (where neither way
  // of the node's turn is allowed, the learner's own turn still is; `escape` replaces all
  // of this). A policy whose
  // commands curve left and right by turns would otherwise dither in place beside whoever
  // refuses its speed, each of its turns allowed and undoing the last.
  double turn_away_after = 0.0;
  // s; > 0: a command is also refused when keeping it this long (the learner's intent, not
  // braked) would bring someone closer than the protective distance where standing still
  // would not: a walker on course to cross the route is waited for before the robot enters
  // their path, instead of being met there when it is too late to get out of the way.
  double lookahead = 0.0;
  double robot_length = 0.455, robot_width = 0.381;  // m, body box centred on base_link
};

struct SsmDecision {
  Twist2D command;
  double scale = 1.0;        // of the learner's command (0 when turning in place or backing away)
  std::string reason;        // "clear", "slowed for person 3", "stopped for sonar return 7", ...
  int limiting = -1;         // id of the obstacle that limited the command, -1 if none
  bool turned_away = false;  // the command is the node's own turn (turn_away_speed)
};

// What one decision needs beyond the command and what is around.
struct DecideContext {
  // The camera measured nothing in its view (its depth image has no valid pixel: on the
  // track, something nearer than the camera can measure fills it): no forward translation is
  // allowed; the learner's turn, backing away and turning away are judged on the obstacles,
  // which must then hold every sonar return in the camera's view too.
  bool blank_ahead = false;
  // Every speed has been refused for turn_away_after: the node's turn replaces the learner's
  // own, tried first the way `turn_sign` (+1 left, -1 right, 0 none yet) says.
  bool held = false;
  double turn_sign = 0.0;
};

// Between decisions: since when every speed has been refused, and the node's turn so far.
struct SsmMemory {
  double refused_since = -1.0;  // stamp of the first refused decision in a row; -1: none
  double turn_sign = 0.0;
};

// Throws std::invalid_argument naming the field when a value is out of range.
void checkSsmConfig(const SsmConfig& c);

// The decision for the learner's command `wanted` given what is around.
SsmDecision decide(const Twist2D& wanted, const std::vector<Obstacle>& around, const SsmConfig& c,
                   const DecideContext& context);
SsmDecision decide(const Twist2D& wanted, const std::vector<Obstacle>& around, const SsmConfig& c,
                   bool blank_ahead = false);

// The decision for the command stamped `stamp` (s), with `memory` of the decisions before it
// (turn_away_after), which it updates.
SsmDecision decideInTurn(double stamp, const Twist2D& wanted, const std::vector<Obstacle>& around,
                         const SsmConfig& c, bool blank_ahead, SsmMemory& memory);

// The smallest surface distance between the robot's body and an obstacle while the robot
// follows `command` for the reaction time and then brakes, and the obstacle walks on at its
// velocity (exposed for tests and the status message).
double predictedSeparation(const Twist2D& command, const Obstacle& o, const SsmConfig& c);

// Surface distance between the robot's body now and the obstacle.
double separationNow(const Obstacle& o, const SsmConfig& c);

// "person 3" or "sonar return 7": how reasons and the status message name an obstacle.
std::string obstacleLabel(const Obstacle& o);

}  // namespace ekf_dqn_safety
