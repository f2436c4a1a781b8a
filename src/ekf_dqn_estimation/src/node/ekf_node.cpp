#include "ekf_node.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <variant>
#include <vector>

#include "node_params.h"

namespace ekf_dqn_estimation {

namespace {

constexpr double kWarningPeriod = 5.0;  // wall s between warnings of one input

constexpr const char* kBadQuaternion = "orientation is not a finite unit quaternion";

}  // namespace

EkfNode::EkfNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : name_(ros::this_node::getName()), nh_(nh), pnh_(pnh) {
  loadParameters();
  // Lockstep waits for a missing sensor transform, so that a tick never depends on when
  // /tf_static arrives; event mode drops the message instead.
  frames_ = std::make_unique<SensorFrames>(name_, base_frame_, mode_ == Mode::kLockstep);
  // Latched: a consumer that connects after tick 0 was published (startup race with the
  // simulator) still gets it, instead of the lockstep loop waiting for it forever.
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("ekf/odom", 10, true);
  prediction_pub_ = nh_.advertise<ekf_dqn_msgs::StatePrediction>("ekf/prediction", 10, true);
  diagnostics_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("diagnostics", 10);
  reset_srv_ = nh_.advertiseService("ekf/reset", &EkfNode::onReset, this);
  subscribe();
  // Diagnostics and stall warnings run on wall time: they never feed back into the
  // estimate, and in lockstep sim time stands still while the node waits.
  const double diag_period = positive(pnh_, "diagnostics_period", 1.0);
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
  // Every value is checked here: a bad one throws std::invalid_argument naming the
  // resolved parameter, and main() exits non-zero with it.
  const std::string mode = param(pnh_, "mode", "lockstep");
  if (mode != "lockstep" && mode != "event") {
    badParameter(pnh_, "mode", "'lockstep' or 'event', got '" + mode + "'");
  }
  mode_ = mode == "event" ? Mode::kEvent : Mode::kLockstep;
  map_frame_ = param(pnh_, "map_frame", "map");
  odom_frame_ = param(pnh_, "odom_frame", "odom");
  base_frame_ = param(pnh_, "base_frame", "base_link");
  publish_tf_ = param(pnh_, "publish_tf", true);
  horizon_ = atLeast(pnh_, "prediction/horizon", 2, 1);
  period_ = positive(pnh_, "prediction/period", 0.1);
  publish_rate_ = nonNegative(pnh_, "event/publish_rate", 0.0);
  reorder_window_ = nonNegative(pnh_, "event/reorder_window", 0.05);
  flush_timeout_ = nonNegative(pnh_, "event/flush_timeout", reorder_window_);
  reorder_ = ReorderBuffer(secondsToStamp(reorder_window_));
  stall_warning_ = positive(pnh_, "lockstep/stall_warning", 5.0);
  queue_size_ = atLeast(pnh_, "queue_size", 1000, 1);

  datum_ = DatumPublisher(nh_, mapDatum(pnh_, "datum"), name_, map_frame_);
  time_guard_ = TimeGuard(nonNegative(pnh_, "time/future_tolerance", 1.0),
                          nonNegative(pnh_, "time/jump_back_tolerance", 0.5));
  limits_.max_wheel_speed = nonNegative(pnh_, "robot/max_wheel_speed", 0.0);
  if (limits_.known()) {
    limits_.wheel_radius = positive(pnh_, "robot/wheel_radius", 0.0);
    limits_.wheel_separation = positive(pnh_, "robot/wheel_separation", 0.0);
  }

  EkfConfig c;
  ProcessNoise& q = c.process_noise;
  q.x = nonNegative(pnh_, "process_noise/x", q.x);
  q.y = nonNegative(pnh_, "process_noise/y", q.y);
  q.yaw = nonNegative(pnh_, "process_noise/yaw", q.yaw);
  q.v = nonNegative(pnh_, "process_noise/v", q.v);
  q.omega = nonNegative(pnh_, "process_noise/omega", q.omega);
  q.v_without_command = nonNegative(pnh_, "process_noise/v_without_command", q.v_without_command);
  q.omega_without_command =
      nonNegative(pnh_, "process_noise/omega_without_command", q.omega_without_command);
  c.command.use = commandUse(pnh_, "command/enabled");
  if (mode_ == Mode::kLockstep && c.command.use == CommandUse::kWhileFresh) {
    // The protocol delivers the command of every tick: always fresh.
    c.command.use = CommandUse::kAlways;
  }
  c.command.timeout = positive(pnh_, "command/timeout", c.command.timeout);
  c.command.time_constant = nonNegative(pnh_, "command/time_constant", c.command.time_constant);
  c.command.v_sigma = nonNegative(pnh_, "command/v_sigma", c.command.v_sigma);
  c.command.omega_sigma = nonNegative(pnh_, "command/omega_sigma", c.command.omega_sigma);
  c.min_variance = positive(pnh_, "min_variance", c.min_variance);
  c.initial_pose << finite(pnh_, "initial/x", 0.0), finite(pnh_, "initial/y", 0.0),
      finite(pnh_, "initial/yaw", 0.0);
  const double sigma_xy = nonNegative(pnh_, "initial/sigma_xy", 10.0);
  c.initial_sigma << sigma_xy, sigma_xy, nonNegative(pnh_, "initial/sigma_yaw", 3.14159);
  c.initial_twist_sigma << nonNegative(pnh_, "initial/sigma_v", 0.5),
      nonNegative(pnh_, "initial/sigma_omega", 0.5);
  loadSensorParameters(c);
  core_ = EkfCore(c);

  enabled_[kInitialPose] = param(pnh_, "initialpose/enabled", true);
  // Names as the simulator writes them in MissionStatus.sensors (its own topic names,
  // before any remapping on this node).
  manifest_names_[param(pnh_, "manifest/initialpose", "initialpose")] = kInitialPose;
  manifest_names_[param(pnh_, "manifest/gps", "gps/fix")] = kGps;
  manifest_names_[param(pnh_, "manifest/imu", "imu/data")] = kImu;
  manifest_names_[param(pnh_, "manifest/wheel_odom", "wheel_odom")] = kOdom;
}

void EkfNode::loadSensorParameters(EkfConfig& c) {
  c.gps_gate = positive(pnh_, "gps/gate", c.gps_gate);
  c.gps_reinit_after = atLeast(pnh_, "gps/reinit_after", c.gps_reinit_after, 0);
  c.imu_gate = positive(pnh_, "imu/gate", c.imu_gate);
  c.imu_rate_gate = positive(pnh_, "imu/rate_gate", c.imu_rate_gate);
  c.odom_gate = positive(pnh_, "wheel_odom/gate", c.odom_gate);
  c.odom_gate_1dof = positive(pnh_, "wheel_odom/gate_1dof", c.odom_gate_1dof);

  overrides_.gps_sigma = nonNegative(pnh_, "gps/sigma", 0.0);
  overrides_.gps_sigma_if_unknown = nonNegative(pnh_, "gps/sigma_if_unknown", 1.0);
  overrides_.gyro_sigma = nonNegative(pnh_, "imu/yaw_rate_sigma", 0.0);
  overrides_.yaw_sigma = nonNegative(pnh_, "imu/yaw_sigma", 0.0);
  overrides_.odom_v_sigma = nonNegative(pnh_, "wheel_odom/v_sigma", 0.0);
  overrides_.odom_omega_sigma = nonNegative(pnh_, "wheel_odom/omega_sigma", 0.0);
  if (pnh_.hasParam("imu/use_yaw")) {
    badParameter(pnh_, "imu/use_yaw", "replaced by imu/fuse [x, y, yaw, v, omega]");
  }
  // [x, y, yaw, v, omega]: what each sensor contributes; all false = not fused.
  const FuseMask gps = fuseMask(pnh_, "gps/fuse", {true, true, false, false, false},
                                {true, true, false, false, false});
  if (gps[kX] != gps[kY]) {
    badParameter(pnh_, "gps/fuse", "x and y together");
  }
  const FuseMask imu = fuseMask(pnh_, "imu/fuse", {false, false, true, false, true},
                                {false, false, true, false, true});
  const FuseMask odom = fuseMask(pnh_, "wheel_odom/fuse", {false, false, false, true, true},
                                 {false, false, false, true, true});
  overrides_.use_imu_yaw = imu[kYaw];
  overrides_.use_imu_yaw_rate = imu[kOmega];
  overrides_.use_odom_v = odom[kV];
  overrides_.use_odom_omega = odom[kOmega];
  enabled_[kGps] = param(pnh_, "gps/enabled", true) && gps[kX];
  enabled_[kImu] = param(pnh_, "imu/enabled", true) && (imu[kYaw] || imu[kOmega]);
  enabled_[kOdom] = param(pnh_, "wheel_odom/enabled", true) && (odom[kV] || odom[kOmega]);
}

template <class M>
void EkfNode::subscribeGuarded(const std::string& topic, int counter,
                               void (EkfNode::*callback)(const boost::shared_ptr<const M>&)) {
  // Backstop: an exception from a callback (a message this code did not anticipate) is
  // logged and counted instead of terminating the node.
  const boost::function<void(const boost::shared_ptr<const M>&)> guarded =
      [this, callback, counter, topic](const boost::shared_ptr<const M>& msg) {
        try {
          (this->*callback)(msg);
        } catch (const std::exception& e) {
          callbackFailed(counter, topic, e);
        }
      };
  subs_.push_back(nh_.subscribe<M>(topic, static_cast<uint32_t>(queue_size_), guarded,
                                   ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
}

void EkfNode::subscribe() {
  if (enabled_[kGps]) {
    subscribeGuarded<sensor_msgs::NavSatFix>("gps/fix", kGps, &EkfNode::onGps);
  }
  if (enabled_[kImu]) {
    subscribeGuarded<sensor_msgs::Imu>("imu/data", kImu, &EkfNode::onImu);
  }
  // wheel_odom is always subscribed: its pose is odom -> base_link for map -> odom.
  subscribeGuarded<nav_msgs::Odometry>("wheel_odom", kOdom, &EkfNode::onOdom);
  subscribeGuarded<geometry_msgs::TwistStamped>("cmd_vel", kCommandCounter, &EkfNode::onCommand);
  if (enabled_[kInitialPose]) {
    subscribeGuarded<geometry_msgs::PoseWithCovarianceStamped>("initialpose", kInitialPose,
                                                               &EkfNode::onInitialPose);
  }
  if (mode_ == Mode::kLockstep) {
    subscribeGuarded<ekf_dqn_msgs::MissionStatus>("mission/status", -1, &EkfNode::onStatus);
  }
}

void EkfNode::callbackFailed(int counter, const std::string& topic, const std::exception& e) {
  ++callback_errors_;
  if (counter >= 0) {
    ++counters_[counter].invalid;
  }
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_callback_error_).toSec() >= kWarningPeriod) {
    last_callback_error_ = now;
    ROS_ERROR_STREAM(name_ << ": message on " << topic << " dropped, its callback threw: "
                           << e.what() << " (" << callback_errors_ << " callback errors so far)");
  }
}

void EkfNode::record(int counter, Status s) {
  counters_[counter].count(s);
  if (!accepted(s)) {
    warnThrottled(counter, toString(s));
  }
}

void EkfNode::reject(int counter, const std::string& reason) {
  ++counters_[counter].invalid;
  warnThrottled(counter, "rejected: " + reason);
}

void EkfNode::warnThrottled(int counter, const std::string& text) {
  // Throttled per input (a call-site throttle would let one noisy sensor hide the others),
  // on wall time because sim time may stand still.
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_warning_[counter]).toSec() >= kWarningPeriod) {
    last_warning_[counter] = now;
    ROS_WARN_STREAM(name_ << ": " << kCounterNames[counter] << " " << text << " ("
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
  ++resets_;
}

std::optional<SensorMount> EkfNode::mountOf(int counter, const std::string& frame) {
  std::optional<SensorMount> m = frames_->mount(frame, kCounterNames[counter]);
  if (!m) {
    ++counters_[counter].no_tf;
  }
  return m;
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

void EkfNode::onGps(const sensor_msgs::NavSatFixConstPtr& msg) {
  if (mode_ == Mode::kEvent && !admitEvent(kGps, msg->header.stamp)) {
    return;
  }
  std::string reason = "no datum yet";
  std::optional<GpsMeasurement> m;
  if (const MapDatum& datum = datum_.forFix(*msg); datum.known()) {
    m = toMeasurement(*msg, datum.get(), overrides_, &reason);
  }
  bool no_tf = false;
  if (m) {
    // The fix is the antenna's position (gps_link), not base_link's.
    const std::optional<SensorMount> mount = mountOf(kGps, msg->header.frame_id);
    no_tf = !mount;
    if (no_tf) {
      m.reset();
    } else {
      m->antenna = mount->translation.head<2>();
    }
  }
  if (mode_ == Mode::kLockstep) {
    if (TickInputs* slot = lockstepSlot(kGps, msg->header.stamp)) {
      slot->gps = m;
      processReadyTicks();
    }
    return;
  }
  if (m) {
    enqueue(TimedEvent{m->stamp, kGps, *m, std::nullopt});
  } else if (!no_tf) {
    reject(kGps, reason);
  }
}

void EkfNode::onImu(const sensor_msgs::ImuConstPtr& msg) {
  if (mode_ == Mode::kEvent && !admitEvent(kImu, msg->header.stamp)) {
    return;
  }
  const std::optional<SensorMount> mount = mountOf(kImu, msg->header.frame_id);
  if (!mount) {
    return;  // never used unrotated
  }
  const ImuMeasurement m = toMeasurement(*msg, overrides_, *mount);
  if (mode_ == Mode::kLockstep) {
    if (TickInputs* slot = lockstepSlot(kImu, msg->header.stamp)) {
      slot->imu = m;
      processReadyTicks();
    }
    return;
  }
  enqueue(TimedEvent{m.stamp, kImu, m, std::nullopt});
}

void EkfNode::onOdom(const nav_msgs::OdometryConstPtr& in) {
  if (mode_ == Mode::kEvent && !admitEvent(kOdom, in->header.stamp)) {
    return;
  }
  // The twist is in child_frame_id: moved to base_link when that is another frame.
  const std::optional<SensorMount> child = mountOf(kOdom, in->child_frame_id);
  if (!child) {
    return;
  }
  nav_msgs::Odometry moved;
  const bool in_base = child->identityRotation() && child->translation.isZero();
  if (!in_base) {
    moved = odomInBase(*in, *child);
  }
  const nav_msgs::Odometry& msg = in_base ? *in : moved;
  const OdomTwistMeasurement m = toMeasurement(msg, overrides_);
  // An invalid pose is dropped, the twist still used: map -> odom is skipped for that
  // tick in lockstep, event mode keeps the last good pose.
  const std::optional<mrpt::math::TPose3D> pose = toPose(msg.pose.pose);
  const auto rejectPose = [&] {
    if (!pose) {
      reject(kOdom, std::string("pose ") + kBadQuaternion + ", pose dropped, twist kept");
    }
  };
  if (mode_ == Mode::kLockstep) {
    if (TickInputs* slot = lockstepSlot(kOdom, msg.header.stamp)) {
      rejectPose();
      if (enabled_[kOdom]) {
        slot->odom = m;
      }
      slot->odom_pose = pose;
      processReadyTicks();
    }
    return;
  }
  if (enabled_[kOdom]) {
    rejectPose();
    enqueue(TimedEvent{m.stamp, kOdom, m, pose});
  } else if (pose) {
    odom_pose_ = pose;
  } else {
    rejectPose();
  }
}

void EkfNode::onCommand(const geometry_msgs::TwistStampedConstPtr& msg) {
  const Stamp t = toStamp(msg->header.stamp);
  Command cmd = toCommand(*msg);
  const std::optional<std::string> violation = commandViolation(cmd, limits_);
  if (mode_ == Mode::kEvent) {
    if (!admitEvent(kCommandCounter, msg->header.stamp)) {
      return;
    }
    if (violation) {
      reject(kCommandCounter, *violation);
      return;
    }
    enqueue(TimedEvent{t, kCommandCounter, cmd, std::nullopt});
    return;
  }
  ++counters_[kCommandCounter].received;
  if (violation) {
    // As the simulator does: the tick still advances, with the base stopped.
    reject(kCommandCounter, *violation + "; a zero command is applied instead");
    cmd = Command();
  }
  switch (assembler_.addCommand(t, cmd)) {
    case CommandAdd::kAdded:
      if (!violation) {
        record(kCommandCounter, Status::kAccepted);
      }
      break;
    case CommandAdd::kStale:
      record(kCommandCounter, Status::kRejectedStale);
      break;
    case CommandAdd::kDuplicate:
      // The simulator applies the first command of a tick; so does the filter.
      ++counters_[kCommandCounter].duplicate;
      warnThrottled(kCommandCounter, "duplicate for its stamp ignored, the first one is kept");
      break;
  }
  processReadyTicks();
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

void EkfNode::onInitialPose(const geometry_msgs::PoseWithCovarianceStampedConstPtr& msg) {
  const std::optional<mrpt::poses::CPosePDFGaussian> pose = toPosePdf(msg->pose);
  if (mode_ == Mode::kLockstep) {
    if (TickInputs* slot = lockstepSlot(kInitialPose, msg->header.stamp)) {
      slot->initial_pose = pose;  // empty: rejected (counted) when the tick is applied
      processReadyTicks();
    }
    return;
  }
  if (!admitEvent(kInitialPose, msg->header.stamp)) {
    return;
  }
  if (!pose) {
    reject(kInitialPose, kBadQuaternion);
    return;
  }
  const Stamp t = std::max(toStamp(msg->header.stamp), core_.stamp());
  const Status s = core_.reset(t, *pose);
  record(kInitialPose, s);
  if (accepted(s)) {
    started_ = true;
    ++resets_;
  }
}

bool EkfNode::onReset(ekf_dqn_msgs::ResetFilter::Request& req,
                      ekf_dqn_msgs::ResetFilter::Response& res) {
  try {
    resetFilter(req, res);
  } catch (const std::exception& e) {
    res.success = false;
    res.message = std::string("reset failed: ") + e.what();
  }
  return true;
}

void EkfNode::resetFilter(const ekf_dqn_msgs::ResetFilter::Request& req,
                          ekf_dqn_msgs::ResetFilter::Response& res) {
  // Applied at the filter's current time; in lockstep the episode's initialpose is the
  // deterministic way to reset, this service is for manual use.
  const Stamp t = std::max(toStamp(req.initial_pose.header.stamp), core_.stamp());
  if (!req.use_initial_pose) {
    core_.reset(t);
    res.success = true;
    res.message = "reset; position from the next GPS fix";
  } else if (const auto pose = toPosePdf(req.initial_pose.pose)) {
    const Status s = core_.reset(t, *pose);
    res.success = accepted(s);
    res.message = res.success ? "reset to the given pose" : toString(s);
  } else {
    res.success = false;
    res.message = std::string("rejected: initial_pose ") + kBadQuaternion;
  }
  if (res.success) {
    started_ = true;
    ++resets_;
  }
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
    ROS_WARN_THROTTLE(stall_warning_, "%s: lockstep stalled, %s", name_.c_str(),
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
  } else if (in.received[kInitialPose]) {
    reject(kInitialPose, kBadQuaternion);  // arrived, could not be converted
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
  // A wheel_odom whose pose was invalid: no map -> odom for this tick rather than one
  // built from another tick's odometry pose.
  publishEstimate(!(in.received[kOdom] && !in.odom_pose));
}

// ---------------------------------------------------------------- output

void EkfNode::publishEstimate(bool with_tf) {
  last_published_ = core_.stamp();
  ++published_;
  odom_pub_.publish(toOdometry(core_, map_frame_, base_frame_));
  prediction_pub_.publish(toPrediction(core_, horizon_, period_, map_frame_, base_frame_));
  if (publish_tf_ && with_tf && odom_pose_) {
    tf_broadcaster_.sendTransform(mapToOdom(core_, *odom_pose_, map_frame_, odom_frame_));
  }
}

}  // namespace ekf_dqn_estimation
