// ROS wrapper of the safety module: pairs RGB and depth by stamp, classifies each frame,
// and gates nav/cmd_vel onto cmd_vel (same stamp; zero while braking). In lockstep the
// command of tick k waits for that tick's manifest and frame (TickGate).
#pragma once

#include <ekf_dqn_msgs/MissionStatus.h>
#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <memory>
#include <string>

#include "ekf_dqn_safety/braking_policy.h"
#include "ekf_dqn_safety/classifier.h"
#include "ekf_dqn_safety/frame_pairer.h"
#include "ekf_dqn_safety/tick_gate.h"

namespace ekf_dqn_safety {

struct NodeOptions {
  bool enabled = true;
  bool lockstep = false;
  std::string model;        // person_near.yaml
  double frame_wait = 2.0;  // wall s a lockstep command waits for its frame
  int threads = 2;          // OpenCV's threads for inference
  BrakingConfig braking;
};

class SafetyRos {
 public:
  // Throws (std::invalid_argument, ModelError) on a bad parameter or model.
  SafetyRos(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  using ImagePtr = sensor_msgs::ImageConstPtr;
  void onRgb(const ImagePtr& m);
  void onDepth(const ImagePtr& m);
  void onManifest(const ekf_dqn_msgs::MissionStatusConstPtr& m);
  void onCommand(const geometry_msgs::TwistStampedConstPtr& m);
  void onTimer(const ros::WallTimerEvent&);
  void classify(const ImagePtr& rgb, const ImagePtr& depth);
  void releaseReady();
  void publish(const geometry_msgs::TwistStamped& cmd, const Decision& d);
  void publishStatus(const ros::Time& stamp, const Decision& d);

  NodeOptions opt_;
  std::unique_ptr<PersonClassifier> classifier_;
  BrakingPolicy policy_;
  FramePairer<ImagePtr, ImagePtr> pairer_;
  TickGate<geometry_msgs::TwistStamped> gate_;
  float last_p_ = 0.0f, last_ms_ = 0.0f;
  unsigned frames_ = 0, gated_ = 0, bad_frames_ = 0;
  ros::Publisher cmd_pub_, status_pub_;
  ros::Subscriber rgb_sub_, depth_sub_, manifest_sub_, cmd_sub_;
  ros::WallTimer timer_;
};

}  // namespace ekf_dqn_safety
