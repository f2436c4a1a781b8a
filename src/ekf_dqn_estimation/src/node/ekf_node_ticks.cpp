// How inputs become filter steps: lockstep ticks assembled by stamp (docs/architecture.md,
// "Lockstep tick rule"), event-mode messages through the reorder window.
#include <algorithm>
#include <type_traits>
#include <variant>

#include "ekf_node.h"

namespace ekf_dqn_estimation {

// ---------------------------------------------------------------- callbacks

TickInputs* EkfNode::lockstepSlot(Input input, const ros::Time& stamp) {
  ++counters_[input].received;
  TickInputs* slot = assembler_.slot(toStamp(stamp));
  if (slot == nullptr) {
    record(input, Status::kRejectedStale);
    return nullptr;
  }
  slot->received[input] = true;
  return slot;
}

void EkfNode::enqueue(TimedEvent e) {
  last_event_wall_ = ros::WallTime::now();
  reorder_.push(std::move(e));
  drainEvents(false);
}

bool EkfNode::admitEvent(int counter, const ros::Time& stamp) {
  ++counters_[counter].received;
  checkClock();
  if (time_guard_.future(toStamp(stamp))) {
    // Applied, it would put the filter time past every later message.
    ++counters_[counter].future;
    warnThrottled(counter, "rejected: stamped more than time/future_tolerance ahead of the clock");
    return false;
  }
  return true;
}

void EkfNode::checkClock() {
  if (!time_guard_.clockJumpedBack(toStamp(ros::Time::now()))) {
    return;
  }
  // A bag played in a loop: everything held belongs to the old timeline.
  ++clock_jumps_;
  ROS_WARN("%s: clock jumped back by %.3f s (bag loop?): filter reset", name_.c_str(),
           time_guard_.lastJumpSeconds());
  reorder_.clear();
  odom_pose_.reset();
  started_ = false;
  last_published_ = -1;
  last_tf_stamp_ = -1;
  ++resets_;
}

void EkfNode::drainEvents(bool flush) {
  while (std::optional<TimedEvent> e = reorder_.pop(flush)) {
    applyEvent(*e);
  }
}

void EkfNode::onFlushTimer(const ros::WallTimerEvent&) {
  // Input stopped (end of a bag, sensor outage): apply what the window still holds.
  if (reorder_.size() > 0 && (ros::WallTime::now() - last_event_wall_).toSec() > flush_timeout_) {
    drainEvents(true);
  }
}

void EkfNode::applyEvent(const TimedEvent& e) {
  if (const Command* cmd = std::get_if<Command>(&e.payload)) {
    // The previous command holds up to this stamp; a late or unstamped one applies from now.
    if (started_ && e.stamp > core_.stamp()) {
      core_.predictTo(e.stamp);
    }
    core_.setCommand(*cmd);
    counters_[kCommandCounter].count(Status::kAccepted);
    return;
  }
  ensureStarted(e.stamp);
  if (e.odom_pose) {
    odom_pose_ = e.odom_pose;
  }
  const Status s = std::visit(
      [this](const auto& m) -> Status {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, Command>) {
          return Status::kAccepted;
        } else {
          return core_.update(m);
        }
      },
      e.payload);
  record(e.source, s);
  if (publish_rate_ <= 0.0 && accepted(s)) {
    publishEstimate();
  }
}

void EkfNode::onStatus(const ekf_dqn_msgs::MissionStatusConstPtr& msg) {
  ++manifests_;
  TickInputs* slot = assembler_.slot(toStamp(msg->header.stamp));
  if (slot == nullptr) {
    ROS_WARN_THROTTLE(5.0, "%s: mission/status for an already published tick ignored",
                      name_.c_str());
    return;
  }
  slot->has_manifest = true;
  slot->episode = msg->episode;
  slot->episode_tick = msg->tick;
  slot->expected.fill(false);
  for (const std::string& name : msg->sensors) {
    const auto it = manifest_names_.find(name);
    if (it != manifest_names_.end()) {
      // wheel_odom is waited for even when disabled: map -> odom needs its pose.
      slot->expected[it->second] = enabled_[it->second] || it->second == kOdom;
    }
  }
  processReadyTicks();
}

void EkfNode::onPublishTimer(const ros::TimerEvent&) {
  if (started_ && core_.stamp() != last_published_) {
    publishEstimate();
  }
}

// ---------------------------------------------------------------- lockstep

void EkfNode::processReadyTicks() {
  while (std::optional<ReadyTick> tick = assembler_.popReady()) {
    applyTick(*tick);
    last_progress_wall_ = ros::WallTime::now();
  }
}

void EkfNode::applyTick(const ReadyTick& tick) {
  const TickInputs& in = tick.inputs;
  if (tick.skipped_ticks > 0) {
    ROS_WARN("%s: started mid-tick, %d incomplete tick(s) skipped", name_.c_str(),
             tick.skipped_ticks);
  }
  if (tick.superseded > 0) {
    ROS_WARN(
        "%s: %d incomplete tick(s) dropped, superseded by tick 0 of episode %u (their "
        "missing input will not come)",
        name_.c_str(), tick.superseded, in.episode);
  }
  if (tick.command_assumed) {
    ROS_WARN("%s: first tick seen is episode tick %u, assuming a zero command before it",
             name_.c_str(), in.episode_tick);
  }
  if (in.initial_pose) {
    const Status s = core_.reset(in.stamp, *in.initial_pose);
    record(kInitialPose, s);
    if (accepted(s)) {
      started_ = true;
      ++resets_;
    }
  }  // an initialpose that arrived unusable was counted when it came
  ensureStarted(in.stamp);
  core_.setCommand(tick.command);
  core_.predictTo(in.stamp);
  if (in.gps) {
    record(kGps, core_.update(*in.gps));
  }  // a fix that arrived unusable (no fix, a non-finite field) was counted when it came
  if (in.imu) {
    record(kImu, core_.update(*in.imu));
  }
  if (in.odom) {
    record(kOdom, core_.update(*in.odom));
  }
  if (in.odom_pose) {
    odom_pose_ = in.odom_pose;
  }
  // A wheel_odom whose pose was invalid: no map -> odom for this tick rather than one
  // built from another tick's odometry pose.
  publishEstimate(!(in.received[kOdom] && !in.odom_pose));
}

}  // namespace ekf_dqn_estimation
