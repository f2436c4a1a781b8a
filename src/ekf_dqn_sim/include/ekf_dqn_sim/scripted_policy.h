// A waypoint controller restricted to the paper's three actions; used by the
// solvability test and the benchmark as a stand-in for a trained agent.
#pragma once

#include <array>
#include <cmath>

#include "ekf_dqn_sim/types.h"

namespace ekf_dqn_sim {

// (w_l, w_r) in rad/s: forward, turn right, turn left (Section 4.1).
inline const std::array<WheelSpeeds, 3>& paperActions() {
  static const std::array<WheelSpeeds, 3> a{{{3.0, 3.0}, {1.5, 1.0}, {1.0, 1.5}}};
  return a;
}

// Steers at the goal: turn while the bearing error exceeds `deadband`.
inline int scriptedAction(const Pose2D& pose, const Vec2& goal, double deadband = 0.1) {
  const double bearing = wrapAngle(std::atan2(goal.y - pose.y, goal.x - pose.x) - pose.theta);
  if (bearing > deadband) return 2;
  if (bearing < -deadband) return 1;
  return 0;
}

}  // namespace ekf_dqn_sim
