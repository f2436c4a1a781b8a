// The robot's drive limits (config/robot.yaml) as the simulator applies them: a command
// whose wheel speeds exceed max_wheel_speed is rejected, like a NaN. ROS-free.
#pragma once

#include <optional>
#include <string>

#include "ekf_dqn_estimation/motion_model.h"

namespace ekf_dqn_estimation {

struct DriveLimits {
  double wheel_radius = 0.0;      // m
  double wheel_separation = 0.0;  // m
  double max_wheel_speed = 0.0;   // rad/s; 0 = no limit known, only non-finite is rejected
  bool known() const { return max_wheel_speed > 0.0; }
  double maxSpeed() const { return max_wheel_speed * wheel_radius; }         // m/s
  double maxYawRate() const { return 2.0 * maxSpeed() / wheel_separation; }  // rad/s
};

// Why the command cannot be applied (non-finite, wheel speed beyond the limit), or nothing.
std::optional<std::string> commandViolation(const Command& command, const DriveLimits& limits);

}  // namespace ekf_dqn_estimation
