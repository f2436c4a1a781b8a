// Pioneer 3-DX parameters and differential-drive kinematics.
#pragma once

#include <cmath>

#include "ekf_dqn_sim/types.h"

namespace ekf_dqn_sim {

// config/robot.yaml is the source: simulator_node requires every key from it. These defaults
// serve ROS-free tools and tests; test SharedFacts keeps them equal to the file.
struct RobotParams {
  double wheel_radius = 0.0975;
  double wheel_separation = 0.331;
  double length = 0.455;  // body box, centred on base_link
  double width = 0.381;
  double height = 0.237;
  double mass = 9.0;
  double max_wheel_speed = 6.0;  // rad/s, |w| above this is rejected
};

inline BodyTwist wheelsToTwist(const WheelSpeeds& w, const RobotParams& p) {
  return {p.wheel_radius * (w.right + w.left) / 2.0,
          p.wheel_radius * (w.right - w.left) / p.wheel_separation};
}

inline WheelSpeeds twistToWheels(const BodyTwist& t, const RobotParams& p) {
  const double half = t.omega * p.wheel_separation / 2.0;
  return {(t.v - half) / p.wheel_radius, (t.v + half) / p.wheel_radius};
}

// Exact unicycle integration over dt at constant twist (arc, not Euler step),
// so odometry and the chord velocity fed to Bullet agree with the closed form.
inline Pose2D integrateArc(const Pose2D& p, const BodyTwist& t, double dt) {
  const double dth = t.omega * dt;
  double dx, dy;
  if (std::abs(dth) < 1e-9) {
    dx = t.v * dt * std::cos(p.theta + dth / 2.0);
    dy = t.v * dt * std::sin(p.theta + dth / 2.0);
  } else {
    const double r = t.v / t.omega;
    dx = r * (std::sin(p.theta + dth) - std::sin(p.theta));
    dy = -r * (std::cos(p.theta + dth) - std::cos(p.theta));
  }
  return {p.x + dx, p.y + dy, wrapAngle(p.theta + dth)};
}

}  // namespace ekf_dqn_sim
