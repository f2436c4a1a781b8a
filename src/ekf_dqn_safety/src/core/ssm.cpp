#include "ekf_dqn_safety/ssm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ekf_dqn_safety {
namespace {

// m: the most the robot and an obstacle may move toward each other between predicted poses
// (the smallest protective distance, so no one is passed through between two of them).
constexpr double kMaxStepTravel = 0.15;
// s: a command that would take longer to brake is refused, not predicted.
constexpr double kLongestStop = 20.0;

// Time to brake a command to a standstill: the body's fastest point (the wheel side when
// turning) decelerates at `decel`.
double stopTime(const Twist2D& t, const SsmConfig& c) {
  const double fastest = std::max(std::abs(t.v), std::abs(t.omega) * c.robot_width / 2.0);
  return fastest / c.decel;
}

// How far along its command the robot has got at time t, in seconds of full command:
// the reaction time at full speed, then a linear ramp down to zero over `stop`.
double commandSeconds(double t, double reaction, double stop) {
  if (t <= reaction) return t;
  const double tau = std::min(t - reaction, stop);
  return reaction + tau - (stop > 0.0 ? tau * tau / (2.0 * stop) : 0.0);
}

double bodyDistance(double px, double py, double x, double y, double theta, const SsmConfig& c) {
  const double dx = px - x, dy = py - y;
  const double cs = std::cos(theta), sn = std::sin(theta);
  const double lx = cs * dx + sn * dy, ly = -sn * dx + cs * dy;
  const double ex = std::max(std::abs(lx) - c.robot_length / 2.0, 0.0);
  const double ey = std::max(std::abs(ly) - c.robot_width / 2.0, 0.0);
  return std::hypot(ex, ey);
}

// Surface distance between the body and the obstacle at t = 0, dt, ..., horizon while the
// robot follows `cmd` for the reaction time and then brakes, and the obstacle walks on; into
// `out`, whose storage a caller reuses across candidates and obstacles.
// The command is held for `hold` seconds (the reaction time; or the whole look-ahead, when
// the learner is assumed to keep its command), then braked.
void separations(const Twist2D& cmd, const Obstacle& o, double horizon, double hold,
                 const SsmConfig& c, std::vector<double>& out) {
  const double stop = stopTime(cmd, c);
  const int n = static_cast<int>(std::ceil(horizon / c.time_step - 1e-9));
  out.clear();
  out.push_back(bodyDistance(o.x, o.y, 0.0, 0.0, 0.0, c));
  for (int i = 1; i <= n; ++i) {
    const double t = std::min(i * c.time_step, horizon);
    const double g = commandSeconds(t, hold, stop);
    const double theta = cmd.omega * g;
    double x = cmd.v * g, y = 0.0;
    if (std::abs(cmd.omega) > 1e-9) {
      const double r = cmd.v / cmd.omega;
      x = r * std::sin(theta);
      y = r * (1.0 - std::cos(theta));
    }
    out.push_back(bodyDistance(o.x + o.vx * t, o.y + o.vy * t, x, y, theta, c));
  }
}

void separations(const Twist2D& cmd, const Obstacle& o, double horizon, const SsmConfig& c,
                 std::vector<double>& out) {
  separations(cmd, o, horizon, c.reaction_time, c, out);
}

std::vector<double> separations(const Twist2D& cmd, const Obstacle& o, double horizon,
                                const SsmConfig& c) {
  std::vector<double> out;
  separations(cmd, o, horizon, c, out);
  return out;
}

// Whether `cmd` brings obstacle `o` closer than `need` at an instant where standing still
// (`standing`, the same instants) would keep it farther, up to the instant they would touch
// a standing robot: after it a straight-line prediction walks them through the body.
bool closerThanStanding(const std::vector<double>& s, const std::vector<double>& standing,
                        double need, double slack) {
  for (size_t k = 0; k < s.size(); ++k) {
    if (s[k] < need && s[k] < standing[k] - slack) return true;
    if (standing[k] <= 0.0) break;
  }
  return false;
}

double required(const Obstacle& o, const SsmConfig& c) {
  return o.kind == ObstacleKind::kPerson ? c.person_separation : c.unknown_separation;
}

// The smallest margin, separation minus the distance required, over every obstacle and
// instant of the window.
double margin(const Twist2D& cmd, const std::vector<Obstacle>& around, double horizon,
              const SsmConfig& c, std::vector<double>& s) {
  double worst = std::numeric_limits<double>::infinity();
  for (const auto& o : around) {
    separations(cmd, o, horizon, c, s);
    worst = std::min(worst, *std::min_element(s.begin(), s.end()) - required(o, c));
  }
  return worst;
}

}  // namespace

std::string obstacleLabel(const Obstacle& o) {
  return (o.kind == ObstacleKind::kPerson ? "person " : "sonar return ") + std::to_string(o.id);
}

double separationNow(const Obstacle& o, const SsmConfig& c) {
  return bodyDistance(o.x, o.y, 0.0, 0.0, 0.0, c);
}

void checkSsmConfig(const SsmConfig& c) {
  auto need = [](bool ok, const char* field, const char* range) {
    if (!ok) throw std::invalid_argument(std::string(field) + " must be " + range);
  };
  need(c.reaction_time >= 0.0 && std::isfinite(c.reaction_time), "reaction_time", ">= 0 s");
  // Below 0.05 m/s^2 a stop from walking speed is predicted over minutes.
  need(c.decel >= 0.05 && c.decel <= 20.0, "decel", "in [0.05, 20] m/s^2");
  need(c.person_separation >= 0.0 && std::isfinite(c.person_separation), "person_separation",
       ">= 0 m");
  need(c.unknown_separation >= 0.0 && std::isfinite(c.unknown_separation), "unknown_separation",
       ">= 0 m");
  need(c.person_approach_speed >= 0.0 && c.person_approach_speed <= 3.0, "person_approach_speed",
       "in [0, 3] m/s");
  need(c.slack >= 0.0 && c.slack < 0.2, "slack", "in [0, 0.2) m");
  need(c.time_step > 0.0 && c.time_step <= 0.5, "time_step", "in (0, 0.5] s");
  need(c.speed_steps >= 1 && c.speed_steps <= 1000, "speed_steps", "in [1, 1000]");
  need(c.lookahead >= 0.0 && c.lookahead <= 10.0, "lookahead", "in [0, 10] s");
  need(c.back_away_speed >= 0.0 && c.back_away_speed <= 1.0, "back_away_speed", "in [0, 1] m/s");
  need(c.turn_away_speed >= 0.0 && c.turn_away_speed <= 3.0, "turn_away_speed", "in [0, 3] rad/s");
  need(c.turn_away_after >= 0.0 && c.turn_away_after <= 60.0, "turn_away_after", "in [0, 60] s");
  need(c.robot_length > 0.0 && c.robot_width > 0.0, "robot_length/robot_width", "> 0 m");
}

double predictedSeparation(const Twist2D& command, const Obstacle& o, const SsmConfig& c) {
  const auto s = separations(command, o, c.reaction_time + stopTime(command, c), c);
  return *std::min_element(s.begin(), s.end());
}

// The obstacle as the decision predicts it: a person closes in at least at
// person_approach_speed, toward the robot's centre.
static Obstacle assumed(const Obstacle& o, const SsmConfig& c) {
  if (o.kind != ObstacleKind::kPerson || c.person_approach_speed <= 0.0) return o;
  const double dist = std::hypot(o.x, o.y);
  if (dist < 1e-9) return o;
  const double ux = -o.x / dist, uy = -o.y / dist;  // toward the robot
  const double closing = o.vx * ux + o.vy * uy;
  Obstacle a = o;
  const double extra = std::max(0.0, c.person_approach_speed - closing);
  a.vx += extra * ux;
  a.vy += extra * uy;
  return a;
}

// Every speed of the learner's command was refused (`limiting` refused the slowest): the
// motion that leaves the most room, judged over the same window. Standing still is the
// default; a translation must beat it by `slack`, a turn in place may not lose more.
static SsmDecision escapeDecision(const Twist2D& wanted, const std::vector<Obstacle>& around,
                                  double horizon, int limiting_id, const std::string& from,
                                  bool may_drive_on, const SsmConfig& c) {
  std::vector<double> s;
  if (c.back_away_speed > 0.0)
    horizon = std::max(horizon, c.reaction_time + c.back_away_speed / c.decel);
  const double still = margin({}, around, horizon, c, s);
  SsmDecision d;
  d.scale = 0.0;
  d.limiting = limiting_id;
  double best = still + c.slack;
  for (int k = may_drive_on ? c.speed_steps : 0; k > 0; --k) {
    const double scale = static_cast<double>(k) / c.speed_steps;
    const Twist2D cmd{wanted.v * scale, wanted.omega * scale};
    if (cmd.v == 0.0) break;  // a turn in place, judged below
    const double m = margin(cmd, around, horizon, c, s);
    if (m > best) {
      best = m;
      d.command = cmd;
      d.scale = scale;
      d.reason = "driving on, clear of " + from;
    }
  }
  if (c.back_away_speed > 0.0) {
    const Twist2D back{-c.back_away_speed, 0.0};
    const double m = margin(back, around, horizon, c, s);
    if (m > best) {
      best = m;
      d.command = back;
      d.scale = 0.0;
      d.reason = "backing away from " + from;
    }
  }
  if (!d.reason.empty()) return d;
  if (wanted.omega != 0.0 &&
      margin({0.0, wanted.omega}, around, horizon, c, s) >= still - c.slack) {
    d.command = {0.0, wanted.omega};
    d.reason = "turning in place, away from " + from;
    return d;
  }
  d.command = {};
  d.reason = "stopped for " + from;
  return d;
}

SsmDecision decide(const Twist2D& wanted, const std::vector<Obstacle>& around, const SsmConfig& c,
                   bool blank_ahead) {
  DecideContext context;
  context.blank_ahead = blank_ahead;
  return decide(wanted, around, c, context);
}

SsmDecision decideInTurn(double stamp, const Twist2D& wanted, const std::vector<Obstacle>& around,
                         const SsmConfig& c, bool blank_ahead, SsmMemory& memory) {
  DecideContext context;
  context.blank_ahead = blank_ahead;
  context.held = c.turn_away_after > 0.0 && memory.refused_since >= 0.0 &&
                 stamp - memory.refused_since >= c.turn_away_after - 1e-9;
  context.turn_sign = memory.turn_sign;
  const SsmDecision d = decide(wanted, around, c, context);
  if (d.scale > 0.0) {
    memory = SsmMemory{};
    return d;
  }
  if (memory.refused_since < 0.0) memory.refused_since = stamp;
  if (d.turned_away) memory.turn_sign = d.command.omega > 0.0 ? 1.0 : -1.0;
  return d;
}

// The config with its time step shortened where the fastest motion judged (the command, the
// node's own turn and reverse, against the fastest obstacle) would move more than
// kMaxStepTravel between two predicted poses: a fast enough command would otherwise pass
// through someone between them.
static SsmConfig withStep(const SsmConfig& config, const Twist2D& wanted,
                          const std::vector<Obstacle>& seen) {
  double robot = std::max({std::abs(wanted.v) + std::abs(wanted.omega) * config.robot_length,
                           config.turn_away_speed * config.robot_length, config.back_away_speed});
  double obstacle = 0.0;
  for (const auto& o : seen) obstacle = std::max(obstacle, std::hypot(o.vx, o.vy));
  obstacle += config.person_approach_speed;  // what assumed() may add
  SsmConfig c = config;
  const double relative = robot + obstacle;
  if (relative * c.time_step > kMaxStepTravel) c.time_step = kMaxStepTravel / relative;
  return c;
}

SsmDecision decide(const Twist2D& wanted, const std::vector<Obstacle>& seen,
                   const SsmConfig& config, const DecideContext& context) {
  SsmDecision d;
  d.command = wanted;
  d.reason = "clear";
  if (stopTime(wanted, config) > kLongestStop) {
    // Nothing real drives like that: a learner's fault, not a motion to predict.
    d.command = {};
    d.scale = 0.0;
    d.reason = "stopped: a command that would take over " +
               std::to_string(static_cast<int>(kLongestStop)) + " s to brake";
    return d;
  }
  const SsmConfig c = withStep(config, wanted, seen);
  const bool forward_refused = context.blank_ahead && wanted.v > 0.0;
  const bool take_over = context.held && c.turn_away_speed > 0.0;
  if (seen.empty() && !forward_refused) return d;
  std::vector<Obstacle> around;
  around.reserve(seen.size());
  for (const auto& o : seen) {
    around.push_back(assumed(o, c));
    if (c.standing_hypothesis && (o.vx != 0.0 || o.vy != 0.0)) {
      Obstacle standing_there = o;
      standing_there.vx = standing_there.vy = 0.0;
      around.push_back(assumed(standing_there, c));
    }
  }
  // Every candidate is judged over the same window, the learner's command's protective
  // time, against standing still at the same instants: wherever a person would come closer
  // than the protective distance, the robot must not be nearer to them than if it stood.
  // Turning in place may sweep a corner `slack` closer; a translation may not come closer
  // at all, or the robot would creep into a person a little every tick.
  const double horizon = c.reaction_time + stopTime(wanted, c);
  std::vector<std::vector<double>> standing(around.size()), standing_long(around.size());
  for (size_t i = 0; i < around.size(); ++i) {
    standing[i] = separations({}, around[i], horizon, c);
    if (c.lookahead > 0.0) standing_long[i] = separations({}, around[i], c.lookahead, c);
  }
  // The obstacle that rules out a candidate, or -1 when the candidate is allowed: over the
  // protective time, and, with a look-ahead, over the command kept that long.
  std::vector<double> s;
  // `window`: a longer protective time than the command's (a motion of the node's own that
  // takes longer to brake), against standing still over the same instants.
  std::vector<double> standing_window;
  auto blocker = [&](const Twist2D& cmd, double slack_override = -1.0, double window = 0.0) {
    const double slack = slack_override >= 0.0 ? slack_override : cmd.v == 0.0 ? c.slack : 1e-9;
    const double h = std::max(horizon, window);
    for (size_t i = 0; i < around.size(); ++i) {
      const double need = required(around[i], c);
      separations(cmd, around[i], h, c, s);
      if (h > horizon) separations({}, around[i], h, c, standing_window);
      if (closerThanStanding(s, h > horizon ? standing_window : standing[i], need, slack))
        return static_cast<int>(i);
      if (c.lookahead <= 0.0) continue;
      separations(cmd, around[i], c.lookahead, c.lookahead, c, s);
      if (closerThanStanding(s, standing_long[i], need, slack)) return static_cast<int>(i);
    }
    return -1;
  };
  int limiting = -1;
  for (int k = forward_refused ? 0 : c.speed_steps; k > 0; --k) {
    const double scale = static_cast<double>(k) / c.speed_steps;
    const Twist2D cmd{wanted.v * scale, wanted.omega * scale};
    const int b = blocker(cmd);
    if (b < 0) {
      d.command = cmd;
      d.scale = scale;
      if (limiting >= 0) {
        d.reason = "slowed for " + obstacleLabel(around[limiting]);
        d.limiting = around[limiting].id;
      }
      return d;
    }
    limiting = b;
  }
  // Every speed was refused, by an obstacle or, with the view blank, by what fills it.
  d.scale = 0.0;
  d.limiting = limiting >= 0 ? around[limiting].id : -1;
  const std::string from =
      limiting >= 0 ? obstacleLabel(around[limiting]) : std::string("the blank view ahead");
  if (c.escape)
    return escapeDecision(wanted, around, horizon, d.limiting, from, !forward_refused, c);
  auto ownTurnAllowed = [&]() { return wanted.omega != 0.0 && blocker({0.0, wanted.omega}) < 0; };
  auto turnInPlace = [&]() {
    d.command = {0.0, wanted.omega};
    d.reason = "turning in place, away from " + from;
    return d;
  };
  if (!take_over && ownTurnAllowed()) return turnInPlace();
  if (c.back_away_speed > 0.0 && limiting >= 0) {
    const Twist2D back{-c.back_away_speed, 0.0};
    // Judged over its own protective time: reversing may take longer to brake than the
    // learner's command would, and whoever is behind must stay clear until it has.
    const double back_horizon = std::max(horizon, c.reaction_time + stopTime(back, c));
    // Worth it when it leaves more room at the instant they would come closest.
    const auto away = separations(back, around[limiting], back_horizon, c);
    const auto still = separations({}, around[limiting], back_horizon, c);
    const auto k =
        static_cast<size_t>(std::min_element(still.begin(), still.end()) - still.begin());
    if (blocker(back, -1.0, back_horizon) < 0 && away[k] > still[k] + c.slack) {
      d.command = back;
      d.reason = "backing away from " + from;
      return d;
    }
  }
  // After backing away, which does more against someone closing in.
  if (c.turn_away_speed > 0.0) {
    // Either way, whichever leaves everyone more room, and without the turn's slack: the node
    // repeats its own turn every tick, so a corner may not creep closer to anyone at all.
    // Held, it keeps the way it went: choosing afresh each tick could swing back and forth.
    const double first = take_over && context.turn_sign < 0.0 ? -1.0 : 1.0;
    bool found = false;
    double best = 0.0;
    for (const double omega : {first * c.turn_away_speed, -first * c.turn_away_speed}) {
      const Twist2D turn{0.0, omega};
      if (blocker(turn, 1e-9) >= 0) continue;
      const double m = margin(turn, around, horizon, c, s);
      if (!found || m > best) {
        found = true;
        best = m;
        d.command = turn;
      }
      if (take_over && context.turn_sign != 0.0) break;
    }
    if (found) {
      d.reason = "turning away from " + from + (take_over ? " (held)" : "");
      d.turned_away = true;
      return d;
    }
  }
  // Held, but the node's own turn is refused either way: the learner's, if it is allowed.
  if (take_over && ownTurnAllowed()) return turnInPlace();
  d.command = {};
  d.reason = "stopped for " + from;
  return d;
}

}  // namespace ekf_dqn_safety
