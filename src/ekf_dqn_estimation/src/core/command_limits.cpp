#include "ekf_dqn_estimation/command_limits.h"

#include <cmath>
#include <sstream>

namespace ekf_dqn_estimation {

std::optional<std::string> commandViolation(const Command& command, const DriveLimits& limits) {
  if (!std::isfinite(command.v) || !std::isfinite(command.omega)) {
    return std::string("non-finite command");
  }
  if (!limits.known()) {
    return std::nullopt;
  }
  const double half = command.omega * limits.wheel_separation / 2.0;
  const double left = (command.v - half) / limits.wheel_radius;
  const double right = (command.v + half) / limits.wheel_radius;
  // The simulator's tolerance: twist -> wheel round trips of limit commands are not exact.
  const double lim = limits.max_wheel_speed * (1.0 + 1e-9) + 1e-12;
  if (std::abs(left) > lim || std::abs(right) > lim) {
    std::ostringstream ss;
    ss << "command (v " << command.v << " m/s, omega " << command.omega
       << " rad/s) needs wheel speeds (" << left << ", " << right << ") beyond +-"
       << limits.max_wheel_speed << " rad/s";
    return ss.str();
  }
  return std::nullopt;
}

}  // namespace ekf_dqn_estimation
