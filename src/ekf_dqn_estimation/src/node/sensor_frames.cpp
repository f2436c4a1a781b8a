#include "sensor_frames.h"

#include <utility>

#include <geometry_msgs/TransformStamped.h>
#include <tf2/exceptions.h>

namespace ekf_dqn_estimation {

namespace {
constexpr double kWarningPeriod = 5.0;  // wall s
constexpr double kPollPeriod = 0.01;    // wall s between tf checks while waiting
}  // namespace

SensorFrames::SensorFrames(std::string node_name, std::string base_frame, bool wait)
    : node_name_(std::move(node_name)),
      base_frame_(std::move(base_frame)),
      wait_(wait),
      listener_(buffer_) {}

std::optional<SensorMount> SensorFrames::mount(const std::string& frame, const char* input) {
  if (frame.empty() || frame == base_frame_) {
    return SensorMount();
  }
  const auto it = cache_.find(frame);
  if (it != cache_.end()) {
    return it->second;
  }
  std::string why;
  // Waiting polls on wall time: in lockstep sim time stands still until this node answers.
  while (!buffer_.canTransform(base_frame_, frame, ros::Time(0), &why)) {
    warnMissing(frame, input, why);
    if (!wait_ || !ros::ok()) {
      ++missing_total_;
      return std::nullopt;
    }
    ros::WallDuration(kPollPeriod).sleep();
  }
  std::optional<SensorMount> m = lookup(frame);
  if (m) {
    cache_[frame] = *m;
  } else {
    ++missing_total_;
  }
  return m;
}

std::optional<SensorMount> SensorFrames::lookup(const std::string& frame) {
  try {
    const geometry_msgs::TransformStamped t =
        buffer_.lookupTransform(base_frame_, frame, ros::Time(0));
    SensorMount m;
    const auto& q = t.transform.rotation;
    m.rotation = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
    m.translation << t.transform.translation.x, t.transform.translation.y,
        t.transform.translation.z;
    return m;
  } catch (const tf2::TransformException& e) {
    warnMissing(frame, "", e.what());
    return std::nullopt;
  }
}

void SensorFrames::warnMissing(const std::string& frame, const char* input,
                               const std::string& why) {
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_warning_).toSec() < kWarningPeriod) {
    return;
  }
  last_warning_ = now;
  ROS_WARN_STREAM(node_name_ << ": no transform " << base_frame_ << " <- " << frame << " for "
                             << input << (wait_ ? "; waiting for it" : "; message dropped") << " ("
                             << missing_total_ << " dropped so far)"
                             << (why.empty() ? "" : ": " + why));
}

}  // namespace ekf_dqn_estimation
