#include "ekf_node.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ekf_dqn_estimation {

namespace {

constexpr double kWarningPeriod = 5.0;  // wall s between warnings of one input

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
  diagnostics_timer_ =
      nh_.createWallTimer(ros::WallDuration(diag_period_), &EkfNode::onDiagnosticsTimer, this);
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

std::optional<SensorMount> EkfNode::mountOf(int counter, const std::string& frame) {
  std::optional<SensorMount> m = frames_->mount(frame, kCounterNames[counter]);
  if (!m) {
    ++counters_[counter].no_tf;
  }
  return m;
}

// ---------------------------------------------------------------- callbacks

void EkfNode::onGps(const sensor_msgs::NavSatFixConstPtr& msg) {
  if (mode_ == Mode::kEvent && !admitEvent(kGps, msg->header.stamp)) {
    return;
  }
  // Checked before the datum sees it: a non-finite first fix must not become the map origin.
  std::string reason = msg->status.status < sensor_msgs::NavSatStatus::STATUS_FIX
                           ? std::string("no fix")
                           : gpsProblem(*msg, overrides_);
  std::optional<GpsMeasurement> m;
  if (reason.empty()) {
    reason = "no datum yet";
    if (const MapDatum& datum = datum_.forFix(*msg); datum.known()) {
      m = toMeasurement(*msg, datum.get(), overrides_, &reason);
    }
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
      if (!m && !no_tf) {
        reject(kGps, reason);
      }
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
  // Every field the measurement reads, by name; a bad one drops the whole message.
  const std::string problem = imuProblem(*msg, overrides_, !mount->identityRotation());
  std::optional<ImuMeasurement> m;
  if (problem.empty()) {
    m = toMeasurement(*msg, overrides_, *mount);
  }
  if (mode_ == Mode::kLockstep) {
    if (TickInputs* slot = lockstepSlot(kImu, msg->header.stamp)) {
      if (!m) {
        reject(kImu, problem);
      }
      slot->imu = m;
      processReadyTicks();
    }
    return;
  }
  if (!m) {
    reject(kImu, problem);
    return;
  }
  enqueue(TimedEvent{m->stamp, kImu, *m, std::nullopt});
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
  const bool in_base = child->identityRotation() && child->translation.isZero();
  // The pose (odom -> base_link, for map -> odom) and the twist (the measurement) are used
  // apart: a bad field drops only its part, and the message is counted invalid once.
  const std::string pose_problem = odomPoseProblem(*in);
  const std::string twist_problem =
      enabled_[kOdom] ? odomTwistProblem(*in, overrides_, !in_base) : std::string();
  nav_msgs::Odometry moved;
  if (!in_base) {
    moved = odomInBase(*in, *child);
  }
  const nav_msgs::Odometry& msg = in_base ? *in : moved;
  std::optional<OdomTwistMeasurement> m;
  if (enabled_[kOdom] && twist_problem.empty()) {
    m = toMeasurement(msg, overrides_);
  }
  // An invalid pose is dropped, the twist still used: map -> odom is skipped for that
  // tick in lockstep, event mode keeps the last good pose.
  std::optional<mrpt::math::TPose3D> pose;
  if (pose_problem.empty()) {
    pose = toPose(msg.pose.pose);
  }
  const auto rejectParts = [&] {
    if (!pose_problem.empty() || !twist_problem.empty()) {
      std::string text;
      if (!pose_problem.empty()) {
        text = pose_problem + (m ? ", pose dropped, twist kept" : ", pose dropped");
      }
      if (!twist_problem.empty()) {
        text += (text.empty() ? "" : "; ") + twist_problem +
                (pose ? ", twist dropped, pose kept" : ", twist dropped");
      }
      reject(kOdom, text);
    }
  };
  if (mode_ == Mode::kLockstep) {
    if (TickInputs* slot = lockstepSlot(kOdom, msg.header.stamp)) {
      rejectParts();
      slot->odom = m;
      slot->odom_pose = pose;
      processReadyTicks();
    }
    return;
  }
  rejectParts();
  if (m) {
    enqueue(TimedEvent{m->stamp, kOdom, *m, pose});
  } else if (pose) {
    odom_pose_ = pose;
  }
}

void EkfNode::onCommand(const geometry_msgs::TwistStampedConstPtr& msg) {
  const Stamp t = toStamp(msg->header.stamp);
  Command cmd = toCommand(*msg);
  std::optional<std::string> violation;
  if (const std::string problem = commandProblem(*msg); !problem.empty()) {
    violation = problem;
  } else {
    violation = commandViolation(cmd, limits_);
  }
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

void EkfNode::onInitialPose(const geometry_msgs::PoseWithCovarianceStampedConstPtr& msg) {
  const std::string problem = poseProblem(msg->pose, "pose.");
  std::optional<mrpt::poses::CPosePDFGaussian> pose;
  if (problem.empty()) {
    pose = toPosePdf(msg->pose);
  }
  if (mode_ == Mode::kLockstep) {
    if (TickInputs* slot = lockstepSlot(kInitialPose, msg->header.stamp)) {
      if (!pose) {
        reject(kInitialPose, problem);
      }
      slot->initial_pose = pose;
      processReadyTicks();
    }
    return;
  }
  if (!admitEvent(kInitialPose, msg->header.stamp)) {
    return;
  }
  if (!pose) {
    reject(kInitialPose, problem);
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
  } else if (const std::string problem = poseProblem(req.initial_pose.pose, "initial_pose.pose.");
             !problem.empty()) {
    res.success = false;
    res.message = "rejected: " + problem;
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

void EkfNode::onDiagnosticsTimer(const ros::WallTimerEvent&) {
  publishDiagnostics();
  if (mode_ == Mode::kLockstep && assembler_.pendingTicks() > 0 &&
      (ros::WallTime::now() - last_progress_wall_).toSec() > stall_warning_) {
    ROS_WARN_THROTTLE(stall_warning_, "%s: lockstep stalled, %s", name_.c_str(),
                      assembler_.describeWaiting().c_str());
  }
}

// ---------------------------------------------------------------- output

void EkfNode::publishEstimate(bool with_tf) {
  // Backstop: the core never stores a non-finite state, and every input is checked; still,
  // nothing non-finite leaves this node (counted suppressed_non_finite, logged).
  const std::vector<PredictedEstimate> ahead = core_.predictAhead(horizon_, period_);
  std::optional<std::string> bad = nonFiniteEstimate(core_.state(), core_.covariance());
  if (!bad) {
    bad = nonFinitePredictions(ahead);
  }
  if (bad) {
    suppressOutput("estimate: " + *bad);
    return;
  }
  last_published_ = core_.stamp();
  ++published_;
  odom_pub_.publish(toOdometry(core_, map_frame_, base_frame_));
  prediction_pub_.publish(toPrediction(core_, ahead, period_, map_frame_, base_frame_));
  // One map -> odom per stamp: several measurements sharing a stamp (event mode) would
  // otherwise repeat it, which every tf2 listener warns about (TF_REPEATED_DATA).
  if (publish_tf_ && with_tf && odom_pose_ && core_.stamp() > last_tf_stamp_) {
    const geometry_msgs::TransformStamped tf =
        mapToOdom(core_, *odom_pose_, map_frame_, odom_frame_);
    if (const std::string problem = transformProblem(tf); !problem.empty()) {
      suppressOutput("map -> odom: " + problem);
      return;
    }
    last_tf_stamp_ = core_.stamp();
    tf_broadcaster_.sendTransform(tf);
  }
}

void EkfNode::suppressOutput(const std::string& what) {
  ++suppressed_non_finite_;
  const ros::WallTime now = ros::WallTime::now();
  if ((now - last_suppressed_warning_).toSec() >= kWarningPeriod) {
    last_suppressed_warning_ = now;
    ROS_ERROR_STREAM(name_ << ": not published, " << what << " (" << suppressed_non_finite_
                           << " outputs suppressed so far)");
  }
}

}  // namespace ekf_dqn_estimation
