// Reads the simulator's ROS parameters (config/sim.yaml, robot.yaml,
// sensors.yaml loaded into the node's private namespace) into the core config.
#pragma once

#include <ekf_dqn_common/strict_params.h>
#include <ros/node_handle.h>

#include <string>

#include "ekf_dqn_sim/simulator.h"

namespace ekf_dqn_sim {

enum class Mode { kLockstep, kRealtime };

struct NodeOptions {
  std::string world_file;
  Mode mode = Mode::kLockstep;
  int seed = 0;
  bool randomize_start = false;
  double real_time_factor = 1.0;
  bool realtime_auto_reset = true;
  double lockstep_timeout = 5.0;  // wall s before a stall warning
  bool lockstep_timeout_exit = false;
  bool wait_for_subscriber = true;  // lockstep: hold tick 0 until mission/status is subscribed
  bool publish_tf = true;
  std::string map_frame = "map", odom_frame = "odom", base_frame = "base_link";
};

struct SimParams {
  NodeOptions options;
  SimConfig config;
};

// Throws std::invalid_argument naming the parameter on a bad value, and listing every
// private parameter the simulator does not know (a misspelling).
SimParams loadParams(const ros::NodeHandle& pnh);

}  // namespace ekf_dqn_sim
