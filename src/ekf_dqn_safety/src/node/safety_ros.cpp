#include "safety_ros.h"

#include <ekf_dqn_common/strict_params.h>
#include <ekf_dqn_msgs/SafetyStatus.h>
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ekf_dqn_safety/sonar_points.h"

namespace ekf_dqn_safety {
namespace {

constexpr char kRgbTopic[] = "camera/rgb/image_raw";
constexpr char kDepthTopic[] = "camera/depth/image_raw";
constexpr char kSonarTopic[] = "sonar";
// s: the longest a command is taken to hold (a longer gap between commands is a pause).
constexpr double kLongestPeriod = 1.0;

NodeOptions loadOptions(const ros::NodeHandle& pnh) {
  NodeOptions o;
  ekf_dqn_common::StrictParams p(pnh, "the ekf_dqn_safety README");
  p.get("enabled", o.enabled);
  p.get("lockstep", o.lockstep);
  p.get("locator", o.perception.backend);
  p.get("model", o.perception.model);
  p.get("frame_wait", o.frame_wait);
  p.get("threads", o.perception.threads);
  p.get("threshold", o.braking.threshold);
  o.perception.threshold = o.braking.threshold;
  p.get("ssd/graph", o.perception.ssd.graph_path);
  p.get("ssd/text_graph", o.perception.ssd.text_graph_path);
  p.get("ssd/input_size", o.perception.ssd.input_width);
  o.perception.ssd.input_height = o.perception.ssd.input_width;
  p.get("ssd/score_threshold", o.perception.ssd.score_threshold);
  p.get("hog/scan_width", o.perception.hog.scan_width);
  p.get("hog/hit_threshold", o.perception.hog.hit_threshold);
  p.get("hog/score_threshold", o.perception.hog.score_threshold);
  p.get("clear_frames", o.braking.clear_frames);
  p.get("camera_timeout", o.braking.camera_timeout);
  std::string blank_depth = "brake";
  p.get("blank_depth", blank_depth);
  p.get("use_sonar", o.use_sonar);
  p.get("sonar_range", o.sonar_range);
  p.get("camera/hfov_deg", o.perception.hfov_deg);
  p.get("camera/mount_x", o.perception.mount_x);
  p.get("camera/mount_y", o.perception.mount_y);
  p.get("camera/min_depth", o.min_depth);
  p.get("camera/max_depth", o.max_depth);
  p.get("ssm/reaction_time", o.ssm.reaction_time);
  // 0: the interval between the learner's commands (the control tick: a command holds
  // that long before the next decision can change it).
  o.reaction_from_commands = o.ssm.reaction_time == 0.0;
  // Until two commands have come, the period is not known: the longest the node counts
  // (decide() caps a period at 1 s), so the first command is not judged as if it held
  // for less time than it may (0.1 s did, for the default task's 0.5 s ticks).
  if (o.reaction_from_commands) o.ssm.reaction_time = kLongestPeriod;
  p.get("ssm/decel", o.ssm.decel);
  p.get("ssm/person_separation", o.ssm.person_separation);
  p.get("ssm/unknown_separation", o.ssm.unknown_separation);
  p.get("ssm/person_approach_speed", o.ssm.person_approach_speed);
  p.get("ssm/standing_hypothesis", o.ssm.standing_hypothesis);
  p.get("ssm/slack", o.ssm.slack);
  p.get("ssm/time_step", o.ssm.time_step);
  p.get("ssm/speed_steps", o.ssm.speed_steps);
  p.get("ssm/back_away_speed", o.ssm.back_away_speed);
  p.get("ssm/escape", o.ssm.escape);
  p.get("ssm/turn_away_speed", o.ssm.turn_away_speed);
  p.get("ssm/turn_away_after", o.ssm.turn_away_after);
  p.get("ssm/lookahead", o.ssm.lookahead);
  p.get("ssm/robot_length", o.ssm.robot_length);
  p.get("ssm/robot_width", o.ssm.robot_width);
  p.get("tracks/gate", o.tracker.gate);
  p.get("tracks/timeout", o.tracker.timeout);
  p.get("tracks/accel_sigma", o.tracker.accel_sigma);
  p.get("tracks/camera_sigma", o.tracker.camera_sigma);
  p.get("tracks/sonar_sigma", o.tracker.sonar_sigma);
  p.rejectUnknown();
  if (!(o.frame_wait > 0)) p.fail("frame_wait", "> 0");
  if (blank_depth != "brake" && blank_depth != "sonar") p.fail("blank_depth", "brake or sonar");
  o.blank_depth_sonar = blank_depth == "sonar";
  if (o.blank_depth_sonar && !o.use_sonar) p.fail("blank_depth", "brake when use_sonar is false");
  const PerceptionOptions& v = o.perception;
  if (v.threads < 1) p.fail("threads", ">= 1");
  const bool network = v.backend == "near" || v.backend == "columns";
  if (!network && v.backend != "ssd" && v.backend != "hog") p.fail("locator", perceptionBackends());
  if (o.enabled && network && v.model.empty()) p.fail("model", "set (the model's .yaml)");
  if (o.enabled && v.backend == "ssd" &&
      (v.ssd.graph_path.empty() || v.ssd.text_graph_path.empty()))
    p.fail("ssd/graph", "set, with ssd/text_graph (launch/safety.launch sets both)");
  if (v.ssd.input_width < 32) p.fail("ssd/input_size", ">= 32 px");
  if (!(v.ssd.score_threshold > 0 && v.ssd.score_threshold < 1))
    p.fail("ssd/score_threshold", "in (0, 1)");
  if (v.hog.scan_width < 0) p.fail("hog/scan_width", ">= 0 px (0: as the frame comes)");
  if (!(v.hog.score_threshold >= 0 && v.hog.score_threshold < 1))
    p.fail("hog/score_threshold", "in [0, 1)");
  if (!(o.sonar_range > 0 && o.sonar_range <= 10)) p.fail("sonar_range", "in (0, 10] m");
  if (!(v.hfov_deg > 0 && v.hfov_deg < 180)) p.fail("camera/hfov_deg", "in (0, 180)");
  if (!(o.min_depth >= 0 && o.max_depth > o.min_depth)) p.fail("camera/max_depth", "> min_depth");
  try {
    checkSsmConfig(o.ssm);
  } catch (const std::invalid_argument& e) {
    p.fail(std::string("ssm/") + e.what(), "in range");
  }
  try {
    checkTrackerConfig(o.tracker);
  } catch (const std::invalid_argument& e) {
    p.fail(std::string("tracks/") + e.what(), "in range");
  }
  return o;
}

BrakingConfig checked(const BrakingConfig& c) {
  try {
    BrakingPolicy probe(c);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("parameter ~") + e.what());
  }
  return c;
}

const char* name() { return ros::this_node::getName().c_str(); }

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

FrameView view(const sensor_msgs::Image& rgb, const sensor_msgs::Image& depth) {
  FrameView f;
  f.width = static_cast<int>(rgb.width);
  f.height = static_cast<int>(rgb.height);
  f.rgb_encoding = rgb.encoding;
  f.depth_encoding = depth.encoding;
  const bool same_size = depth.width == rgb.width && depth.height == rgb.height;
  const bool rgb_ok = rgb.data.size() >= static_cast<size_t>(rgb.step) * rgb.height;
  const bool depth_ok =
      depth.data.size() >= static_cast<size_t>(depth.step) * depth.height && !depth.is_bigendian;
  if (same_size && rgb_ok && depth_ok) {
    f.rgb = rgb.data.data();
    f.rgb_step = rgb.step;
    f.depth = reinterpret_cast<const float*>(depth.data.data());
    f.depth_step = depth.step;
  }
  return f;
}

CloudView cloudView(const sensor_msgs::PointCloud2& m) {
  CloudView c;
  for (const auto& f : m.fields)
    c.fields.push_back({f.name, f.offset, f.datatype == sensor_msgs::PointField::FLOAT32});
  c.point_step = m.point_step;
  c.points = static_cast<std::size_t>(m.width) * m.height;
  c.data = m.data.data();
  c.size = m.data.size();
  c.big_endian = m.is_bigendian;
  return c;
}

}  // namespace

SafetyRos::SafetyRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : opt_(loadOptions(pnh)),
      health_(checked(opt_.braking)),
      tracker_(opt_.tracker),
      ssm_(opt_.ssm),
      gate_(opt_.frame_wait) {
  cmd_pub_ = nh.advertise<geometry_msgs::TwistStamped>("cmd_vel", 10);
  status_pub_ = nh.advertise<ekf_dqn_msgs::SafetyStatus>("safety/status", 10);
  const auto hints = ros::TransportHints().tcpNoDelay();
  cmd_sub_ = nh.subscribe("nav/cmd_vel", 10, &SafetyRos::onCommand, this, hints);
  if (!opt_.enabled) {
    ROS_WARN("%s: disabled (~enabled false): nav/cmd_vel passes to cmd_vel unchanged", name());
    return;
  }
  cv::setNumThreads(opt_.perception.threads);
  try {
    perception_ = makePerception(opt_.perception);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("parameter ~locator: ") + e.what());
  }
  const auto& input = perception_.input;
  const std::string size =
      input ? std::to_string(input->width) + "x" + std::to_string(input->height) : "any size";
  rgb_sub_ = nh.subscribe(kRgbTopic, 4, &SafetyRos::onRgb, this, hints);
  depth_sub_ = nh.subscribe(kDepthTopic, 4, &SafetyRos::onDepth, this, hints);
  if (opt_.use_sonar) sonar_sub_ = nh.subscribe(kSonarTopic, 4, &SafetyRos::onSonar, this, hints);
  if (opt_.lockstep) {
    manifest_sub_ = nh.subscribe("mission/status", 10, &SafetyRos::onManifest, this, hints);
    timer_ = nh.createWallTimer(ros::WallDuration(0.02), &SafetyRos::onTimer, this);
  }
  ROS_INFO("%s: %s, frames %s, sonar %s, protective distance %.2f m (people) / %.2f m (unknown)%s",
           name(), perception_.locator->name().c_str(), size.c_str(), opt_.use_sonar ? "on" : "off",
           opt_.ssm.person_separation, opt_.ssm.unknown_separation,
           opt_.lockstep ? ", lockstep" : "");
}

void SafetyRos::noticeClockReset() {
  const double now = ros::Time::now().toSec();
  // The clock went back by more than a track lives (a simulator restarted, a bag played
  // again): what was tracked and dead-reckoned belongs to the old time.
  if (last_now_ >= 0.0 && now < last_now_ - opt_.tracker.timeout) {
    ROS_WARN("%s: the clock went back from %.3f to %.3f s: tracks cleared", name(), last_now_, now);
    tracker_.reset();
    pose_ = Pose2{};
    last_out_ = Twist2D{};
    last_decision_ = -1.0;
    memory_ = SsmMemory{};
    // The sensors' ages are of the old time too: brake until the new time's first frame
    // and scan, as at start-up.
    health_.reset();
    people_stamp_ = sonar_stamp_ = -1.0;
  }
  last_now_ = now;
}

void SafetyRos::onRgb(const ImagePtr& m) {
  if (auto pair = pairer_.addRgb(m->header.stamp.toNSec(), m)) locate(pair->first, pair->second);
}

void SafetyRos::onDepth(const ImagePtr& m) {
  if (auto pair = pairer_.addDepth(m->header.stamp.toNSec(), m)) locate(pair->first, pair->second);
}

void SafetyRos::locate(const ImagePtr& rgb, const ImagePtr& depth) {
  const double stamp = rgb->header.stamp.toSec();
  const FrameView f = view(*rgb, *depth);
  Decision d;
  const auto problem = perception_.frameProblem(f);
  people_.clear();
  blank_view_ = problem && *problem == kBlankDepth && opt_.blank_depth_sonar;
  if (blank_view_) {
    // The camera works and sees nothing it can measure: nothing for the locator, and the
    // decision knows the view is blank.
    ++blank_frames_;
    ROS_INFO_THROTTLE(
        5.0,
        "%s: a frame with no valid depth: no driving on, the sonar judges the rest (%u so far)",
        name(), blank_frames_);
    d = health_.onFrame(stamp, 0.0);
  } else if (problem) {
    ++bad_frames_;
    ROS_WARN_THROTTLE(5.0, "%s: braking on a frame it cannot read: %s (%u so far)", name(),
                      problem->c_str(), bad_frames_);
    d = health_.onBadFrame(stamp, *problem);
  } else {
    try {
      const auto t0 = std::chrono::steady_clock::now();
      people_ = perception_.locator->locate(f);
      last_ms_ =
          std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - t0).count();
      last_p_ = perception_.locator->frameScore(people_);
      ++frames_;
      d = health_.onFrame(stamp, 0.0);
    } catch (const std::exception& e) {
      ++bad_frames_;
      ROS_WARN_THROTTLE(5.0, "%s: braking: the locator failed: %s", name(), e.what());
      d = health_.onBadFrame(stamp, std::string("locator failed: ") + e.what());
    }
  }
  people_stamp_ = stamp;
  // Outside lockstep a frame is stamped by the camera, not by any command: it goes into
  // the tracks now, at its own time, and the decisions read them predicted to theirs.
  if (!opt_.lockstep) {
    noticeClockReset();
    if (!people_.empty()) tracker_.update(stamp, poseAt(stamp), people_, {}, {});
  }
  if (opt_.lockstep) {
    gate_.onFrameDone(rgb->header.stamp.toNSec());
    releaseReady();
  } else {
    publishStatus(rgb->header.stamp, d, nullptr, {});
  }
}

void SafetyRos::onSonar(const sensor_msgs::PointCloud2ConstPtr& m) {
  std::string problem;
  auto points = sonarPoints(cloudView(*m), opt_.sonar_range, &problem);
  if (!problem.empty()) {
    // Not a scan: the sonar's fail-safe (a tick's scan missing, scans that stop) sees none.
    ROS_WARN_THROTTLE(5.0, "%s: sonar ignored: %s", name(), problem.c_str());
    return;
  }
  sonar_ = std::move(points);
  sonar_stamp_ = m->header.stamp.toSec();
  if (opt_.lockstep) {
    gate_.onSonarDone(m->header.stamp.toNSec());
    releaseReady();
  } else {
    noticeClockReset();
    std::vector<PersonPoint> unlabelled, in_view;
    splitSonar(unlabelled, in_view);
    tracker_.update(sonar_stamp_, poseAt(sonar_stamp_), {}, unlabelled, in_view);
  }
}

Pose2 SafetyRos::poseAt(double stamp) const {
  if (last_decision_ < 0.0) return pose_;
  const double dt = std::clamp(stamp - last_decision_, -kLongestPeriod, kLongestPeriod);
  return integrate(pose_, last_out_, dt);
}

void SafetyRos::splitSonar(std::vector<PersonPoint>& unlabelled,
                           std::vector<PersonPoint>& in_view) const {
  const double half = opt_.perception.hfov_deg * M_PI / 360.0;
  for (const auto& p : sonar_) {
    const double depth = p.x - opt_.perception.mount_x;
    // A blank view labels nothing: every return in it may be a person.
    const bool seen = !blank_view_ && depth >= opt_.min_depth && depth <= opt_.max_depth &&
                      std::abs(std::atan2(p.y - opt_.perception.mount_y, depth)) < half;
    (seen ? in_view : unlabelled).push_back(p);
  }
}

void SafetyRos::onManifest(const ekf_dqn_msgs::MissionStatusConstPtr& m) {
  const auto& s = m->sensors;
  auto lists = [&](const char* t) { return std::find(s.begin(), s.end(), t) != s.end(); };
  if (m->tick == 0) {
    // A new episode: the robot was put somewhere else; nothing tracked still applies.
    tracker_.reset();
    pose_ = Pose2{};
    last_out_ = Twist2D{};
    last_decision_ = -1.0;
    memory_ = SsmMemory{};
  }
  gate_.onManifest(m->header.stamp.toNSec(), lists(kRgbTopic) || lists(kDepthTopic),
                   opt_.use_sonar && lists(kSonarTopic));
  releaseReady();
}

void SafetyRos::onCommand(const geometry_msgs::TwistStampedConstPtr& m) {
  if (!opt_.enabled) {
    publishStatus(m->header.stamp, {false, "disabled"}, nullptr, {});
    cmd_pub_.publish(*m);
    return;
  }
  if (!opt_.lockstep) {
    noticeClockReset();
    geometry_msgs::TwistStamped cmd = *m;
    if (cmd.header.stamp.isZero()) cmd.header.stamp = ros::Time::now();
    const double stamp = cmd.header.stamp.toSec();
    Decision health = health_.forCommand(stamp);
    // The sonar's fail-safe, as the camera's: scans that stop coming brake.
    if (!health.braking && opt_.use_sonar &&
        (sonar_stamp_ < 0.0 || stamp - sonar_stamp_ > opt_.braking.camera_timeout))
      health = {true, sonar_stamp_ < 0.0 ? "no sonar scan yet" : "sonar scans stopped"};
    decide(cmd, health);
    return;
  }
  if (!gate_.addCommand(m->header.stamp.toNSec(), *m, wallNow()))
    ROS_WARN_THROTTLE(5.0, "%s: a second or late command for stamp %.3f was dropped", name(),
                      m->header.stamp.toSec());
  releaseReady();
}

void SafetyRos::onTimer(const ros::WallTimerEvent&) { releaseReady(); }

void SafetyRos::releaseReady() {
  for (const auto& r : gate_.release(wallNow())) {
    const double stamp = r.command.header.stamp.toSec();
    Decision health;
    if (r.frame_missing) {
      ROS_WARN_THROTTLE(5.0, "%s: the frame of tick %.3f did not come within %.1f s: braking",
                        name(), stamp, opt_.frame_wait);
      health = health_.onMissingFrame(stamp);
    } else {
      health = health_.forCommand(stamp);
      // Fail-safe as for a missing frame: without the manifest the node cannot know what
      // was due; without the scan, nothing watches the sides and the back.
      if (r.manifest_missing) {
        ROS_WARN_THROTTLE(5.0, "%s: no mission/status for tick %.3f within %.1f s: braking", name(),
                          stamp, opt_.frame_wait);
        health = {true, "manifest of this tick missing"};
      } else if (r.sonar_missing) {
        ROS_WARN_THROTTLE(5.0,
                          "%s: the sonar scan of tick %.3f did not come within %.1f s: braking",
                          name(), stamp, opt_.frame_wait);
        health = {true, "sonar scan of this tick missing"};
      }
    }
    decide(r.command, health);
  }
}

void SafetyRos::decide(const geometry_msgs::TwistStamped& cmd, const Decision& given) {
  const double stamp = cmd.header.stamp.toSec();
  Decision health = given;
  if (!std::isfinite(cmd.twist.linear.x) || !std::isfinite(cmd.twist.angular.z)) {
    // Nothing non-finite may reach the base or the dead reckoning the tracks stand on.
    ROS_WARN_THROTTLE(5.0, "%s: a command with NaN or Inf: stopping", name());
    health = {true, "command not finite"};
  }
  if (last_decision_ >= 0.0 && stamp > last_decision_) {
    const double period = std::min(stamp - last_decision_, kLongestPeriod);
    pose_ = integrate(pose_, last_out_, period);
    if (opt_.reaction_from_commands) ssm_.reaction_time = std::max(period, 0.02);
  }
  // A command stamped before the last one (outside lockstep) does not turn the dead
  // reckoning's time back.
  last_decision_ = std::max(last_decision_, stamp);
  const bool scan_now = opt_.lockstep && std::abs(sonar_stamp_ - stamp) < 1e-6;
  if (blank_view_ && !scan_now && !health.braking) {
    // Nothing but this instant's scan can vet a turn the camera cannot see.
    health = {true, "blank view without this tick's sonar scan"};
  }
  if (opt_.lockstep) {
    // The tick's own frame and scan, stamped with the command: nothing else is due.
    static const std::vector<PersonPoint> none;
    const auto& people = std::abs(people_stamp_ - stamp) < 1e-6 ? people_ : none;
    std::vector<PersonPoint> unlabelled, in_view;
    if (scan_now) splitSonar(unlabelled, in_view);
    tracker_.update(stamp, pose_, people, unlabelled, in_view);
  } else {
    // Frames and scans went in as they came: only predict the tracks to this instant.
    tracker_.update(stamp, pose_, {}, {}, {});
  }
  const auto around = tracker_.around(pose_);
  geometry_msgs::TwistStamped out = cmd;
  SsmDecision d;
  if (health.braking) {
    memory_ = SsmMemory{};
    out.twist = geometry_msgs::Twist();
    d.scale = 0.0;
    d.command = {};
    d.reason = health.reason;
  } else {
    d = decideInTurn(stamp, {cmd.twist.linear.x, cmd.twist.angular.z}, around, ssm_, blank_view_,
                     memory_);
    out.twist = geometry_msgs::Twist();
    out.twist.linear.x = d.command.v;
    out.twist.angular.z = d.command.omega;
    if (d.scale == 1.0) out.twist = cmd.twist;  // untouched, bit for bit
  }
  last_out_ = {out.twist.linear.x, out.twist.angular.z};
  const bool changed = health.braking || d.scale < 1.0;
  if (changed) ++gated_;
  // Status first: whoever waits on the next tick has this tick's status by then.
  publishStatus(cmd.header.stamp, {changed, d.reason}, &d, around);
  cmd_pub_.publish(out);
}

void SafetyRos::publishStatus(const ros::Time& stamp, const Decision& health, const SsmDecision* d,
                              const std::vector<Obstacle>& around) {
  ekf_dqn_msgs::SafetyStatus s;
  s.header.stamp = stamp;
  s.header.frame_id = "base_link";
  s.braking = health.braking;
  s.p_person_near = last_p_;
  s.threshold = static_cast<float>(opt_.braking.threshold);
  s.reason = health.reason;
  s.inference_ms = last_ms_;
  s.frames_classified = frames_;
  s.commands_gated = gated_;
  s.speed_scale = d ? static_cast<float>(d->scale) : 1.0f;
  s.linear_out = d ? static_cast<float>(d->command.v) : 0.0f;
  s.angular_out = d ? static_cast<float>(d->command.omega) : 0.0f;
  s.tracks = static_cast<uint32_t>(around.size());
  s.nearest_range = -1.0f;
  s.locator = perception_.locator ? perception_.locator->name() : "";
  if (d && d->limiting >= 0)
    for (const auto& o : around)
      if (o.id == d->limiting) s.limiting = obstacleLabel(o);
  double best = 1e9;
  for (const auto& o : around) {
    const double r = separationNow(o, ssm_);
    if (r >= best) continue;
    best = r;
    const double dist = std::hypot(o.x, o.y);
    s.nearest_range = static_cast<float>(r);
    s.nearest_bearing = static_cast<float>(std::atan2(o.y, o.x));
    s.nearest_closing_speed =
        dist > 1e-9 ? static_cast<float>(-(o.x * o.vx + o.y * o.vy) / dist) : 0.0f;
    s.nearest_kind = o.kind == ObstacleKind::kPerson ? "person" : "unknown";
  }
  status_pub_.publish(s);
}

}  // namespace ekf_dqn_safety
