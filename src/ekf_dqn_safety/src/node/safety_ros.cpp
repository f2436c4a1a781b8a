#include "safety_ros.h"

#include <ekf_dqn_common/strict_params.h>
#include <ekf_dqn_msgs/SafetyStatus.h>
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>

namespace ekf_dqn_safety {
namespace {

constexpr char kRgbTopic[] = "camera/rgb/image_raw";
constexpr char kDepthTopic[] = "camera/depth/image_raw";

NodeOptions loadOptions(const ros::NodeHandle& pnh) {
  NodeOptions o;
  ekf_dqn_common::StrictParams p(pnh, "the ekf_dqn_safety README");
  p.get("enabled", o.enabled);
  p.get("lockstep", o.lockstep);
  p.get("model", o.model);
  p.get("frame_wait", o.frame_wait);
  p.get("threads", o.threads);
  p.get("threshold", o.braking.threshold);
  p.get("clear_frames", o.braking.clear_frames);
  p.get("camera_timeout", o.braking.camera_timeout);
  p.rejectUnknown();
  if (!(o.frame_wait > 0)) p.fail("frame_wait", "> 0");
  if (o.threads < 1) p.fail("threads", ">= 1");
  if (o.enabled && o.model.empty()) p.fail("model", "set (the model's .yaml)");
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

}  // namespace

SafetyRos::SafetyRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : opt_(loadOptions(pnh)), policy_(checked(opt_.braking)), gate_(opt_.frame_wait) {
  cmd_pub_ = nh.advertise<geometry_msgs::TwistStamped>("cmd_vel", 10);
  status_pub_ = nh.advertise<ekf_dqn_msgs::SafetyStatus>("safety/status", 10);
  const auto hints = ros::TransportHints().tcpNoDelay();
  cmd_sub_ = nh.subscribe("nav/cmd_vel", 10, &SafetyRos::onCommand, this, hints);
  if (!opt_.enabled) {
    ROS_WARN("%s: disabled (~enabled false): nav/cmd_vel passes to cmd_vel unchanged", name());
    return;
  }
  cv::setNumThreads(opt_.threads);
  classifier_ = std::make_unique<PersonClassifier>(loadModelInfo(opt_.model));
  rgb_sub_ = nh.subscribe(kRgbTopic, 4, &SafetyRos::onRgb, this, hints);
  depth_sub_ = nh.subscribe(kDepthTopic, 4, &SafetyRos::onDepth, this, hints);
  if (opt_.lockstep) {
    manifest_sub_ = nh.subscribe("mission/status", 10, &SafetyRos::onManifest, this, hints);
    timer_ = nh.createWallTimer(ros::WallDuration(0.02), &SafetyRos::onTimer, this);
  }
  const ModelInfo& m = classifier_->info();
  ROS_INFO(
      "%s: %s (%s), %dx%d, threshold %.2f, release after %d clear frames, camera "
      "timeout %.2f s%s",
      name(), m.onnx_path.c_str(), m.arch.c_str(), m.width, m.height, opt_.braking.threshold,
      opt_.braking.clear_frames, opt_.braking.camera_timeout, opt_.lockstep ? ", lockstep" : "");
}

void SafetyRos::onRgb(const ImagePtr& m) {
  if (auto pair = pairer_.addRgb(m->header.stamp.toNSec(), m)) classify(pair->first, pair->second);
}

void SafetyRos::onDepth(const ImagePtr& m) {
  if (auto pair = pairer_.addDepth(m->header.stamp.toNSec(), m))
    classify(pair->first, pair->second);
}

void SafetyRos::classify(const ImagePtr& rgb, const ImagePtr& depth) {
  const double stamp = rgb->header.stamp.toSec();
  const FrameView f = view(*rgb, *depth);
  Decision d;
  if (const auto problem = frameProblem(f, classifier_->info())) {
    ++bad_frames_;
    ROS_WARN_THROTTLE(5.0, "%s: braking on a frame it cannot classify: %s (%u so far)", name(),
                      problem->c_str(), bad_frames_);
    d = policy_.onBadFrame(stamp, *problem);
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    last_p_ = classifier_->pNear(makeBlob(f, classifier_->info()));
    last_ms_ =
        std::chrono::duration<float, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++frames_;
    d = policy_.onFrame(stamp, last_p_);
  }
  if (opt_.lockstep) {
    // One status per tick, the command's: the learner reads it as "my command was gated".
    gate_.onFrameDone(rgb->header.stamp.toNSec());
    releaseReady();
  } else {
    publishStatus(rgb->header.stamp, d);
  }
}

void SafetyRos::onManifest(const ekf_dqn_msgs::MissionStatusConstPtr& m) {
  const auto& s = m->sensors;
  const bool camera = std::find(s.begin(), s.end(), kRgbTopic) != s.end() ||
                      std::find(s.begin(), s.end(), kDepthTopic) != s.end();
  gate_.onManifest(m->header.stamp.toNSec(), camera);
  releaseReady();
}

void SafetyRos::onCommand(const geometry_msgs::TwistStampedConstPtr& m) {
  if (!opt_.enabled) {
    publishStatus(m->header.stamp, {false, "disabled"});
    cmd_pub_.publish(*m);
    return;
  }
  if (!opt_.lockstep) {
    geometry_msgs::TwistStamped cmd = *m;
    if (cmd.header.stamp.isZero()) cmd.header.stamp = ros::Time::now();
    publish(cmd, policy_.forCommand(cmd.header.stamp.toSec()));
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
    Decision d;
    if (r.frame_missing) {
      ROS_WARN_THROTTLE(5.0, "%s: the frame of tick %.3f did not come within %.1f s: braking",
                        name(), r.command.header.stamp.toSec(), opt_.frame_wait);
      d = policy_.onMissingFrame(r.command.header.stamp.toSec());
    } else {
      if (r.manifest_missing)
        ROS_WARN_THROTTLE(5.0, "%s: no mission/status for tick %.3f within %.1f s", name(),
                          r.command.header.stamp.toSec(), opt_.frame_wait);
      d = policy_.forCommand(r.command.header.stamp.toSec());
    }
    publish(r.command, d);
  }
}

void SafetyRos::publish(const geometry_msgs::TwistStamped& cmd, const Decision& d) {
  // Status first: whoever waits on the next tick has this tick's status by then.
  if (d.braking) ++gated_;
  publishStatus(cmd.header.stamp, d);
  if (d.braking) {
    geometry_msgs::TwistStamped zero;
    zero.header = cmd.header;
    cmd_pub_.publish(zero);
  } else {
    cmd_pub_.publish(cmd);
  }
}

void SafetyRos::publishStatus(const ros::Time& stamp, const Decision& d) {
  ekf_dqn_msgs::SafetyStatus s;
  s.header.stamp = stamp;
  s.header.frame_id = "camera_optical_frame";
  s.braking = d.braking;
  s.p_person_near = last_p_;
  s.threshold = static_cast<float>(opt_.braking.threshold);
  s.reason = d.reason;
  s.inference_ms = last_ms_;
  s.frames_classified = frames_;
  s.commands_gated = gated_;
  status_pub_.publish(s);
}

}  // namespace ekf_dqn_safety
