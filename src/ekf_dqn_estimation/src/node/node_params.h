// Strictly typed, range-checked private parameters of ekf_node: a wrong type or value
// throws std::invalid_argument naming the resolved parameter (main exits with it).
#pragma once

#include <array>
#include <string>

#include <ros/node_handle.h>

#include "ekf_dqn_estimation/ekf_core.h"
#include "ekf_dqn_estimation/geo_datum.h"

namespace ekf_dqn_estimation {

[[noreturn]] void badParameter(const ros::NodeHandle& nh, const std::string& name,
                               const std::string& requirement);

// The parameter, or the fallback when it is not set; set with the wrong type (2.0 for an
// integer, a quoted number, 1 for a bool) it is an error, never the default.
template <class T>
T param(const ros::NodeHandle& nh, const std::string& name, const T& fallback);
std::string param(const ros::NodeHandle& nh, const std::string& name, const char* fallback);

double nonNegative(const ros::NodeHandle& nh, const std::string& name, double fallback);
double positive(const ros::NodeHandle& nh, const std::string& name, double fallback);
double finite(const ros::NodeHandle& nh, const std::string& name, double fallback);
int atLeast(const ros::NodeHandle& nh, const std::string& name, int fallback, int min);

// What a sensor contributes, in state order [x, y, yaw, v, omega] (the 5-state analogue of
// robot_localization's 15-element masks); `allowed` are the entries the sensor can provide.
using FuseMask = std::array<bool, kStateDim>;
FuseMask fuseMask(const ros::NodeHandle& nh, const std::string& name, const FuseMask& fallback,
                  const FuseMask& allowed);

// `command/enabled`: true, false or "auto" (default).
CommandUse commandUse(const ros::NodeHandle& nh, const std::string& name);

// `datum`: "auto" (also when unset) or {latitude, longitude, altitude}.
MapDatum mapDatum(const ros::NodeHandle& nh, const std::string& name);

}  // namespace ekf_dqn_estimation
