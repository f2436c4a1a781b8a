// Where a person of the world file stands at episode time t (closed form).
#pragma once

#include "ekf_dqn_sim/world_config.h"

namespace ekf_dqn_sim {

Vec2 personPosition(const PersonSpec& p, double t);

}  // namespace ekf_dqn_sim
