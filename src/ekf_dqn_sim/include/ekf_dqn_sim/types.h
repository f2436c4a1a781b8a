// Plain value types shared by the simulator core; no ROS, no Bullet.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace ekf_dqn_sim {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

// Wheel angular velocities in rad/s: the simulator's action space.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
};

// Body twist in base_link: linear.x and angular.z.
struct BodyTwist {
  double v = 0.0;
  double omega = 0.0;
};

using Rgb = std::array<uint8_t, 3>;

inline double wrapAngle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  while (a > kPi) a -= 2.0 * kPi;
  while (a < -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace ekf_dqn_sim
