// Event mode: holds measurements and commands for a short window of message time and
// releases them in stamp order, so that topics arriving with different latencies (live
// sensors, bag playback) are not rejected as stale. ROS-free.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <variant>

#include <mrpt/math/TPose3D.h>

#include "ekf_dqn_estimation/ekf_core.h"

namespace ekf_dqn_estimation {

struct TimedEvent {
  Stamp stamp = 0;
  int source = 0;  // applied in this order among equal stamps (a command last)
  std::variant<GpsMeasurement, ImuMeasurement, OdomTwistMeasurement, Command> payload;
  std::optional<mrpt::math::TPose3D> odom_pose;
};

class ReorderBuffer {
 public:
  explicit ReorderBuffer(Stamp window = 0) : window_(window) {}

  void push(TimedEvent e) {
    newest_ = std::max(newest_, e.stamp);
    const std::pair<Stamp, int> key(e.stamp, e.source);
    events_.emplace(key, std::move(e));
  }

  // The oldest event once it is `window` older than the newest stamp seen (or any, on flush).
  std::optional<TimedEvent> pop(bool flush = false) {
    if (events_.empty()) {
      return std::nullopt;
    }
    auto it = events_.begin();
    if (!flush && it->first.first > newest_ - window_) {
      return std::nullopt;
    }
    TimedEvent e = std::move(it->second);
    events_.erase(it);
    return e;
  }

  std::size_t size() const { return events_.size(); }

  // Forgets every event and the newest stamp seen (the clock went back).
  void clear() {
    events_.clear();
    newest_ = std::numeric_limits<Stamp>::min() / 2;
  }

 private:
  Stamp window_;
  Stamp newest_ = std::numeric_limits<Stamp>::min() / 2;
  std::multimap<std::pair<Stamp, int>, TimedEvent> events_;
};

}  // namespace ekf_dqn_estimation
