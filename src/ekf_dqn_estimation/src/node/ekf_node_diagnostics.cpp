// ekf_node's diagnostics: per-input counters and the filter's own.
#include <diagnostic_msgs/KeyValue.h>

#include "ekf_node.h"

namespace ekf_dqn_estimation {

const char* const kCounterNames[] = {"initialpose", "gps", "imu", "wheel_odom", "cmd_vel"};

namespace {

diagnostic_msgs::KeyValue keyValue(const std::string& key, std::uint64_t value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = std::to_string(value);
  return kv;
}

}  // namespace

void SensorCounters::count(Status s) {
  switch (s) {
    case Status::kAccepted:
    case Status::kInitialized:
      ++accepted;
      break;
    case Status::kRejectedOutlier:
      ++outlier;
      break;
    case Status::kRejectedStale:
      ++stale;
      break;
    default:
      ++invalid;
  }
}

void EkfNode::publishDiagnostics() {
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  diagnostic_msgs::DiagnosticStatus filter;
  filter.name = "ekf_node: filter";
  filter.hardware_id = "ekf";
  filter.level = diagnostic_msgs::DiagnosticStatus::OK;
  filter.message = mode_ == Mode::kLockstep ? "lockstep" : "event";
  filter.values.push_back(keyValue("published", published_));
  filter.values.push_back(keyValue("resets", resets_));
  filter.values.push_back(keyValue("manifests", manifests_));
  filter.values.push_back(keyValue("pending_ticks", assembler_.pendingTicks()));
  filter.values.push_back(keyValue("skipped_ticks", assembler_.skippedTotal()));
  filter.values.push_back(keyValue("orphan_stamps", assembler_.orphansTotal()));
  filter.values.push_back(keyValue("superseded_ticks", assembler_.supersededTotal()));
  filter.values.push_back(keyValue("callback_errors", callback_errors_));
  filter.values.push_back(keyValue("suppressed_non_finite", suppressed_non_finite_));
  filter.values.push_back(keyValue("clock_jumps", clock_jumps_));
  array.status.push_back(filter);
  for (int i = 0; i <= kCommandCounter; ++i) {
    const SensorCounters& c = counters_[i];
    diagnostic_msgs::DiagnosticStatus s;
    s.name = std::string("ekf_node: ") + kCounterNames[i];
    s.hardware_id = "ekf";
    s.level = (c.invalid + c.stale + c.future + c.no_tf > 0)
                  ? diagnostic_msgs::DiagnosticStatus::WARN
                  : diagnostic_msgs::DiagnosticStatus::OK;
    s.message = c.invalid + c.stale + c.outlier + c.future + c.no_tf > 0 ? "rejections" : "ok";
    s.values.push_back(keyValue("received", c.received));
    s.values.push_back(keyValue("accepted", c.accepted));
    s.values.push_back(keyValue("rejected_outlier", c.outlier));
    s.values.push_back(keyValue("rejected_invalid", c.invalid));
    s.values.push_back(keyValue("rejected_stale", c.stale));
    s.values.push_back(keyValue("rejected_future", c.future));
    s.values.push_back(keyValue("rejected_no_tf", c.no_tf));
    if (i == kCommandCounter) {
      s.values.push_back(keyValue("rejected_duplicate", c.duplicate));
    }
    array.status.push_back(s);
  }
  diagnostics_pub_.publish(array);
}

}  // namespace ekf_dqn_estimation
