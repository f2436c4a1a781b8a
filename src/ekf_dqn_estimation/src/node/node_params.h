// The ekf_node parameters that are more than one typed value (the strict reader itself is
// ekf_dqn_common/strict_params.h, shared with the other nodes).
#pragma once

#include <array>
#include <string>

#include <ekf_dqn_common/strict_params.h>

#include "ekf_dqn_estimation/ekf_core.h"
#include "ekf_dqn_estimation/geo_datum.h"

namespace ekf_dqn_estimation {

using ekf_dqn_common::StrictParams;

// What a sensor contributes, in state order [x, y, yaw, v, omega] (the 5-state analogue of
// robot_localization's 15-element masks); `allowed` are the entries the sensor can provide.
using FuseMask = std::array<bool, kStateDim>;
FuseMask fuseMask(StrictParams& p, const std::string& name, const FuseMask& fallback,
                  const FuseMask& allowed);

// `command/enabled`: true, false or "auto" (default).
CommandUse commandUse(StrictParams& p, const std::string& name);

// `datum` (required): "auto" or {latitude, longitude, altitude}.
MapDatum mapDatum(StrictParams& p, const std::string& name);

// `prediction/period` (required): seconds, or the name of the parameter that holds them. The
// stack gives "/simulator/control_period", so the tick is set in one place.
double predictionPeriod(StrictParams& p, const std::string& name);

}  // namespace ekf_dqn_estimation
