#include "ekf_node.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <variant>
#include <vector>

#include <diagnostic_msgs/KeyValue.h>

namespace ekf_dqn_estimation {

namespace {

const char* const kCounterNames[] = {"initialpose", "gps", "imu", "wheel_odom", "cmd_vel"};
constexpr double kWarningPeriod = 5.0;  // wall s between warnings of one input

template <class T>
T param(const ros::NodeHandle& nh, const std::string& name, const T& fallback) {
  T value;
  nh.param<T>(name, value, fallback);
  return value;
}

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

EkfNode::EkfNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  loadParameters();
  // Latched: a consumer that connects after tick 0 was published (startup race with the
  // simulator) still gets it, instead of the lockstep loop waiting for it forever.
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("ekf/odom", 10, true);
  prediction_pub_ = nh_.advertise<ekf_dqn_msgs::StatePrediction>("ekf/prediction", 10, true);
  diagnostics_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("diagnostics", 10);
  reset_srv_ = nh_.advertiseService("ekf/reset", &EkfNode::onReset, this);
  subscribe();
  // Diagnostics and stall warnings run on wall time: they never feed back into the
  // estimate, and in lockstep sim time stands still while the node waits.
  const double diag_period = param(pnh_, "diagnostics_period", 1.0);
  diagnostics_timer_ =
      nh_.createWallTimer(ros::WallDuration(diag_period), &EkfNode::onDiagnosticsTimer, this);
  if (mode_ == Mode::kEvent && publish_rate_ > 0.0) {
    publish_timer_ =
        nh_.createTimer(ros::Duration(1.0 / publish_rate_), &EkfNode::onPublishTimer, this);
  }
  if (mode_ == Mode::kEvent && reorder_window_ > 0.0) {
    flush_timer_ = nh_.createWallTimer(ros::WallDuration(std::max(0.01, reorder_window_)),
                                       &EkfNode::onFlushTimer, this);
  }
  last_progress_wall_ = last_event_wall_ = ros::WallTime::now();
}

void EkfNode::loadParameters() {
  const std::string mode = param<std::string>(pnh_, "mode", "lockstep");
  if (mode != "lockstep" && mode != "event") {
    ROS_FATAL("ekf_node: mode must be 'lockstep' or 'event', got '%s'", mode.c_str());
    throw std::invalid_argument("ekf_node: bad mode " + mode);
  }
  mode_ = mode == "event" ? Mode::kEvent : Mode::kLockstep;
  map_frame_ = param<std::string>(pnh_, "map_frame", "map");
  odom_frame_ = param<std::string>(pnh_, "odom_frame", "odom");
  base_frame_ = param<std::string>(pnh_, "base_frame", "base_link");
  publish_tf_ = param(pnh_, "publish_tf", true);
  horizon_ = std::max(1, param(pnh_, "prediction/horizon", 2));
  period_ = param(pnh_, "prediction/period", 0.1);
  publish_rate_ = param(pnh_, "event/publish_rate", 0.0);
  reorder_window_ = std::max(0.0, param(pnh_, "event/reorder_window", 0.05));
  reorder_ = ReorderBuffer(secondsToStamp(reorder_window_));
  stall_warning_ = param(pnh_, "lockstep/stall_warning", 5.0);
  queue_size_ = std::max(1, param(pnh_, "queue_size", 1000));

  datum_.latitude = param(pnh_, "datum/latitude", 0.0);
  datum_.longitude = param(pnh_, "datum/longitude", 0.0);
  datum_.altitude = param(pnh_, "datum/altitude", 0.0);

  EkfConfig c;
  ProcessNoise& q = c.process_noise;
  q.x = param(pnh_, "process_noise/x", q.x);
  q.y = param(pnh_, "process_noise/y", q.y);
  q.yaw = param(pnh_, "process_noise/yaw", q.yaw);
  q.v = param(pnh_, "process_noise/v", q.v);
  q.omega = param(pnh_, "process_noise/omega", q.omega);
  c.command.enabled = param(pnh_, "command/enabled", c.command.enabled);
  c.command.time_constant = param(pnh_, "command/time_constant", c.command.time_constant);
  c.command.v_sigma = param(pnh_, "command/v_sigma", c.command.v_sigma);
  c.command.omega_sigma = param(pnh_, "command/omega_sigma", c.command.omega_sigma);
  c.min_variance = param(pnh_, "min_variance", c.min_variance);
  c.initial_pose << param(pnh_, "initial/x", 0.0), param(pnh_, "initial/y", 0.0),
      param(pnh_, "initial/yaw", 0.0);
  c.initial_sigma << param(pnh_, "initial/sigma_xy", 10.0), param(pnh_, "initial/sigma_xy", 10.0),
      param(pnh_, "initial/sigma_yaw", 3.14159);
  c.initial_twist_sigma << param(pnh_, "initial/sigma_v", 0.5),
      param(pnh_, "initial/sigma_omega", 0.5);
  c.gps_gate = param(pnh_, "gps/gate", c.gps_gate);
  c.gps_reinit_after = param(pnh_, "gps/reinit_after", c.gps_reinit_after);
  c.imu_gate = param(pnh_, "imu/gate", c.imu_gate);
  c.odom_gate = param(pnh_, "wheel_odom/gate", c.odom_gate);
  core_ = EkfCore(c);

  overrides_.gps_sigma = param(pnh_, "gps/sigma", 0.0);
  overrides_.gps_sigma_if_unknown = param(pnh_, "gps/sigma_if_unknown", 1.0);
  overrides_.gyro_sigma = param(pnh_, "imu/yaw_rate_sigma", 0.0);
  overrides_.yaw_sigma = param(pnh_, "imu/yaw_sigma", 0.0);
  overrides_.use_imu_yaw = param(pnh_, "imu/use_yaw", true);
  overrides_.odom_v_sigma = param(pnh_, "wheel_odom/v_sigma", 0.0);
  overrides_.odom_omega_sigma = param(pnh_, "wheel_odom/omega_sigma", 0.0);

  enabled_[kInitialPose] = param(pnh_, "initialpose/enabled", true);
  enabled_[kGps] = param(pnh_, "gps/enabled", true);
  enabled_[kImu] = param(pnh_, "imu/enabled", true);
  enabled_[kOdom] = param(pnh_, "wheel_odom/enabled", true);
  // Names as the simulator writes them in MissionStatus.sensors (its own topic names,
  // before any remapping on this node).
  manifest_names_[param<std::string>(pnh_, "manifest/initialpose", "initialpose")] = kInitialPose;
  manifest_names_[param<std::string>(pnh_, "manifest/gps", "gps/fix")] = kGps;
  manifest_names_[param<std::string>(pnh_, "manifest/imu", "imu/data")] = kImu;
  manifest_names_[param<std::string>(pnh_, "manifest/wheel_odom", "wheel_odom")] = kOdom;
}

void EkfNode::subscribe() {
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  const uint32_t q = static_cast<uint32_t>(queue_size_);
  if (enabled_[kGps]) {
    subs_.push_back(nh_.subscribe("gps/fix", q, &EkfNode::onGps, this, hints));
  }
  if (enabled_[kImu]) {
    subs_.push_back(nh_.subscribe("imu/data", q, &EkfNode::onImu, this, hints));
  }
  // wheel_odom is always subscribed: its pose is odom -> base_link for map -> odom.
  subs_.push_back(nh_.subscribe("wheel_odom", q, &EkfNode::onOdom, this, hints));
  subs_.push_back(nh_.subscribe("cmd_vel", q, &EkfNode::onCommand, this, hints));
  if (enabled_[kInitialPose]) {
    subs_.push_back(nh_.subscribe("initialpose", q, &EkfNode::onInitialPose, this, hints));
  }
  if (mode_ == Mode::kLockstep) {
    subs_.push_back(nh_.subscribe("mission/status", q, &EkfNode::onStatus, this, hints));
  }
}

void EkfNode::record(int counter, Status s) {
  counters_[counter].count(s);
  // Throttled per input (a call-site throttle would let one noisy sensor hide the others),
  // on wall time because sim time may stand still.
  const ros::WallTime now = ros::WallTime::now();
  if (!accepted(s) && (now - last_warning_[counter]).toSec() >= kWarningPeriod) {
    last_warning_[counter] = now;
    ROS_WARN_STREAM("ekf_node: " << kCounterNames[counter] << " " << toString(s) << " ("
                                 << counters_[counter].received << " received so far)");
  }
}

void EkfNode::ensureStarted(Stamp t) {
  if (!started_) {
    core_.reset(t);
    started_ = true;
  }
}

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
  ++counters_[e.source].received;
  last_event_wall_ = ros::WallTime::now();
  reorder_.push(std::move(e));
  drainEvents(false);
}

void EkfNode::drainEvents(bool flush) {
  while (std::optional<TimedEvent> e = reorder_.pop(flush)) {
    applyEvent(*e);
  }
}

void EkfNode::onFlushTimer(const ros::WallTimerEvent&) {
  // Input stopped (end of a bag, sensor outage): apply what the window still holds.
  if (reorder_.size() > 0 && (ros::WallTime::now() - last_event_wall_).toSec() > reorder_window_) {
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

void EkfNode::onGps(const sensor_msgs::NavSatFixConstPtr& msg) {
  std::string reason;
  const std::optional<GpsMeasurement> m = toMeasurement(*msg, datum_, overrides_, &reason);
  if (mode_ == Mode::kLockstep) {
    if (TickInputs* slot = lockstepSlot(kGps, msg->header.stamp)) {
      slot->gps = m;
      processReadyTicks();
    }
    return;
  }
  if (m) {
    enqueue(TimedEvent{m->stamp, kGps, *m, std::nullopt});
  } else {
    ++counters_[kGps].received;
    ++counters_[kGps].invalid;
  }
}

void EkfNode::onImu(const sensor_msgs::ImuConstPtr& msg) {
  const ImuMeasurement m = toMeasurement(*msg, overrides_);
  if (mode_ == Mode::kLockstep) {
    if (TickInputs* slot = lockstepSlot(kImu, msg->header.stamp)) {
      slot->imu = m;
      processReadyTicks();
    }
    return;
  }
  enqueue(TimedEvent{m.stamp, kImu, m, std::nullopt});
}

void EkfNode::onOdom(const nav_msgs::OdometryConstPtr& msg) {
  const OdomTwistMeasurement m = toMeasurement(*msg, overrides_);
  const mrpt::math::TPose3D pose = toPose(msg->pose.pose);
  if (mode_ == Mode::kLockstep) {
    if (TickInputs* slot = lockstepSlot(kOdom, msg->header.stamp)) {
      if (enabled_[kOdom]) {
        slot->odom = m;
      }
      slot->odom_pose = pose;
      processReadyTicks();
    }
    return;
  }
  if (enabled_[kOdom]) {
    enqueue(TimedEvent{m.stamp, kOdom, m, pose});
  } else {
    odom_pose_ = pose;
  }
}

void EkfNode::onCommand(const geometry_msgs::TwistStampedConstPtr& msg) {
  const Stamp t = toStamp(msg->header.stamp);
  const Command cmd = toCommand(*msg);
  if (!std::isfinite(cmd.v) || !std::isfinite(cmd.omega)) {
    ++counters_[kCommandCounter].received;
    record(kCommandCounter, Status::kRejectedNonFinite);
    return;
  }
  if (mode_ == Mode::kLockstep) {
    ++counters_[kCommandCounter].received;
    record(kCommandCounter,
           assembler_.addCommand(t, cmd) ? Status::kAccepted : Status::kRejectedStale);
    processReadyTicks();
    return;
  }
  enqueue(TimedEvent{t, kCommandCounter, cmd, std::nullopt});
}

void EkfNode::onStatus(const ekf_dqn_msgs::MissionStatusConstPtr& msg) {
  ++manifests_;
  TickInputs* slot = assembler_.slot(toStamp(msg->header.stamp));
  if (slot == nullptr) {
    ROS_WARN_THROTTLE(5.0, "ekf_node: mission/status for an already published tick ignored");
    return;
  }
  slot->has_manifest = true;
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

void EkfNode::onInitialPose(const geometry_msgs::PoseWithCovarianceStampedConstPtr& msg) {
  const mrpt::poses::CPosePDFGaussian pose = toPosePdf(msg->pose);
  if (mode_ == Mode::kLockstep) {
    if (TickInputs* slot = lockstepSlot(kInitialPose, msg->header.stamp)) {
      slot->initial_pose = pose;
      processReadyTicks();
    }
    return;
  }
  ++counters_[kInitialPose].received;
  const Stamp t = std::max(toStamp(msg->header.stamp), core_.stamp());
  const Status s = core_.reset(t, pose);
  record(kInitialPose, s);
  if (accepted(s)) {
    started_ = true;
    ++resets_;
  }
}

bool EkfNode::onReset(ekf_dqn_msgs::ResetFilter::Request& req,
                      ekf_dqn_msgs::ResetFilter::Response& res) {
  // Applied at the filter's current time; in lockstep the episode's initialpose is the
  // deterministic way to reset, this service is for manual use.
  const Stamp t = std::max(toStamp(req.initial_pose.header.stamp), core_.stamp());
  if (!req.use_initial_pose) {
    core_.reset(t);
    res.success = true;
    res.message = "reset; position from the next GPS fix";
  } else {
    const Status s = core_.reset(t, toPosePdf(req.initial_pose.pose));
    res.success = accepted(s);
    res.message = res.success ? "reset to the given pose" : toString(s);
  }
  if (res.success) {
    started_ = true;
    ++resets_;
  }
  return true;
}

void EkfNode::onPublishTimer(const ros::TimerEvent&) {
  if (started_ && core_.stamp() != last_published_) {
    publishEstimate();
  }
}

void EkfNode::onDiagnosticsTimer(const ros::WallTimerEvent&) {
  publishDiagnostics();
  if (mode_ == Mode::kLockstep && assembler_.pendingTicks() > 0 &&
      (ros::WallTime::now() - last_progress_wall_).toSec() > stall_warning_) {
    ROS_WARN_THROTTLE(stall_warning_, "ekf_node: lockstep stalled, %s",
                      assembler_.describeWaiting().c_str());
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
    ROS_WARN("ekf_node: started mid-tick, %d incomplete tick(s) skipped", tick.skipped_ticks);
  }
  if (tick.command_assumed) {
    ROS_WARN("ekf_node: first tick seen is episode tick %u, assuming a zero command before it",
             in.episode_tick);
  }
  if (in.initial_pose) {
    const Status s = core_.reset(in.stamp, *in.initial_pose);
    record(kInitialPose, s);
    if (accepted(s)) {
      started_ = true;
      ++resets_;
    }
  } else if (in.received[kInitialPose]) {
    record(kInitialPose, Status::kRejectedNonFinite);
  }
  ensureStarted(in.stamp);
  core_.setCommand(tick.command);
  core_.predictTo(in.stamp);
  if (in.gps) {
    record(kGps, core_.update(*in.gps));
  } else if (in.received[kGps]) {
    record(kGps, Status::kRejectedNonFinite);  // arrived without a fix
  }
  if (in.imu) {
    record(kImu, core_.update(*in.imu));
  }
  if (in.odom) {
    record(kOdom, core_.update(*in.odom));
  }
  if (in.odom_pose) {
    odom_pose_ = in.odom_pose;
  }
  publishEstimate();
}

// ---------------------------------------------------------------- output

void EkfNode::publishEstimate() {
  last_published_ = core_.stamp();
  ++published_;
  odom_pub_.publish(toOdometry(core_, map_frame_, base_frame_));
  prediction_pub_.publish(toPrediction(core_, horizon_, period_, map_frame_, base_frame_));
  if (publish_tf_ && odom_pose_) {
    tf_broadcaster_.sendTransform(mapToOdom(core_, *odom_pose_, map_frame_, odom_frame_));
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
  array.status.push_back(filter);
  for (int i = 0; i <= kCommandCounter; ++i) {
    const SensorCounters& c = counters_[i];
    diagnostic_msgs::DiagnosticStatus s;
    s.name = std::string("ekf_node: ") + kCounterNames[i];
    s.hardware_id = "ekf";
    s.level = (c.invalid + c.stale > 0) ? diagnostic_msgs::DiagnosticStatus::WARN
                                        : diagnostic_msgs::DiagnosticStatus::OK;
    s.message = c.invalid + c.stale + c.outlier > 0 ? "rejections" : "ok";
    s.values.push_back(keyValue("received", c.received));
    s.values.push_back(keyValue("accepted", c.accepted));
    s.values.push_back(keyValue("rejected_outlier", c.outlier));
    s.values.push_back(keyValue("rejected_invalid", c.invalid));
    s.values.push_back(keyValue("rejected_stale", c.stale));
    array.status.push_back(s);
  }
  diagnostics_pub_.publish(array);
}

}  // namespace ekf_dqn_estimation
