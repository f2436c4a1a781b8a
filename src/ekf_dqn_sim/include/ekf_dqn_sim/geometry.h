// 2-D overlap tests used to validate world files and start poses.
#pragma once

#include "ekf_dqn_sim/diff_drive.h"
#include "ekf_dqn_sim/world_config.h"

namespace ekf_dqn_sim {

struct RobotFootprint {
  double length = RobotParams().length;
  double width = RobotParams().width;
};

// Distance from a point to a yawed box footprint (0 inside).
double circleBoxDistance(const Vec2& p, const BoxSpec& b);

// The point of a yawed box footprint nearest to p (p itself when inside).
Vec2 closestPointOnBox(const Vec2& p, const BoxSpec& b);

// Separating-axis test of the robot's rectangle against a box footprint.
bool robotOverlapsBox(const Pose2D& pose, const RobotFootprint& fp, const BoxSpec& b);

}  // namespace ekf_dqn_sim
