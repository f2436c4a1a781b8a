// Where each sensor frame sits on the base, from tf2 (REP-105: sensor frames are static
// children of base_link). Mounts are static, so each one is looked up once and cached.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "ekf_dqn_estimation/sensor_mount.h"

namespace ekf_dqn_estimation {

class SensorFrames {
 public:
  // wait: block until a missing transform arrives (lockstep: a tick must not depend on
  // when /tf_static comes in); otherwise a missing transform is reported at once.
  SensorFrames(std::string node_name, std::string base_frame, bool wait);

  // The mount of `frame` in base_link; identity for an empty frame or base_link itself.
  // nullopt, with a throttled warning naming both frames, while tf does not have it.
  std::optional<SensorMount> mount(const std::string& frame, const char* input);
  std::uint64_t missingTotal() const { return missing_total_; }

 private:
  std::optional<SensorMount> lookup(const std::string& frame);
  void warnMissing(const std::string& frame, const char* input, const std::string& why);

  std::string node_name_;
  std::string base_frame_;
  bool wait_;
  // Listening from the start: a bag's latched /tf_static is then in before its data.
  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;
  std::map<std::string, SensorMount> cache_;
  std::uint64_t missing_total_ = 0;
  ros::WallTime last_warning_;
};

}  // namespace ekf_dqn_estimation
