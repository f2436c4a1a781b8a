// ROS wrapper of the safety module: pairs RGB and depth by stamp, finds people in each
// frame (a PersonLocator backend), reads the sonar ring, tracks both, and gates
// nav/cmd_vel onto cmd_vel with speed and separation monitoring (same stamp; the largest
// safe share of the learner's command). In lockstep the command of tick k waits for that
// tick's manifest, frame and sonar scan (TickGate).
#pragma once

#include <ekf_dqn_msgs/MissionStatus.h>
#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <memory>
#include <string>
#include <vector>

#include "ekf_dqn_safety/braking_policy.h"
#include "ekf_dqn_safety/frame_pairer.h"
#include "ekf_dqn_safety/perception.h"
#include "ekf_dqn_safety/person_tracker.h"
#include "ekf_dqn_safety/ssm.h"
#include "ekf_dqn_safety/tick_gate.h"

namespace ekf_dqn_safety {

struct NodeOptions {
  bool enabled = true;
  bool lockstep = false;
  PerceptionOptions perception;  // the backend, its model and the camera as mounted
  double frame_wait = 2.0;       // wall s a lockstep command waits for its frame
  bool use_sonar = true;
  double sonar_range = 2.5;                 // m: returns farther away are not tracked
  double min_depth = 0.5, max_depth = 4.5;  // what the depth camera can measure
  BrakingConfig braking;                    // fail-safe: frames that stop coming or cannot be read
  // ~blank_depth, a frame with no valid depth pixel: "brake" (false) treats it as a bad frame
  // (the fail-safe); "sonar" (true) as a camera that sees nothing it can measure: no driving
  // on, the rest judged on the sonar ring, every return in the camera's view counted as
  // unlabelled (and, without this tick's scan, brake).
  bool blank_depth_sonar = false;
  SsmConfig ssm;
  bool reaction_from_commands = true;  // ssm/reaction_time 0: the command period
  TrackerConfig tracker;
};

class SafetyRos {
 public:
  // Throws (std::invalid_argument, ModelError) on a bad parameter or model.
  SafetyRos(ros::NodeHandle& nh, ros::NodeHandle& pnh);

 private:
  using ImagePtr = sensor_msgs::ImageConstPtr;
  void onRgb(const ImagePtr& m);
  void onDepth(const ImagePtr& m);
  void onSonar(const sensor_msgs::PointCloud2ConstPtr& m);
  void onManifest(const ekf_dqn_msgs::MissionStatusConstPtr& m);
  void onCommand(const geometry_msgs::TwistStampedConstPtr& m);
  void onTimer(const ros::WallTimerEvent&);
  void locate(const ImagePtr& rgb, const ImagePtr& depth);
  // Outside lockstep (no tick 0 says a new episode began): clears the tracks when the
  // ROS clock has gone back.
  void noticeClockReset();
  // The robot's pose at `stamp`, dead-reckoned from the last decision's.
  Pose2 poseAt(double stamp) const;
  // Sonar returns split into those the camera could label (in view) and the rest.
  void splitSonar(std::vector<PersonPoint>& unlabelled, std::vector<PersonPoint>& in_view) const;
  void releaseReady();
  // Tracks what is around at the command's stamp and publishes the gated command.
  void decide(const geometry_msgs::TwistStamped& cmd, const Decision& health);
  void publishStatus(const ros::Time& stamp, const Decision& health, const SsmDecision* d,
                     const std::vector<Obstacle>& around);

  const NodeOptions opt_;
  Perception perception_;
  BrakingPolicy health_;
  PersonTracker tracker_;
  SsmConfig ssm_;     // opt_.ssm with the reaction time the command period gives
  SsmMemory memory_;  // of the decisions so far in this episode (ssm/turn_away_after)
  FramePairer<ImagePtr, ImagePtr> pairer_;
  TickGate<geometry_msgs::TwistStamped> gate_;
  std::vector<PersonPoint> people_, sonar_;  // of the newest frame / scan
  double people_stamp_ = -1.0, sonar_stamp_ = -1.0;
  bool blank_view_ = false;  // the newest frame measured nothing (blank_depth "sonar")
  Pose2 pose_;               // dead reckoning from the commands this node let through
  double last_decision_ = -1.0;
  double last_now_ = -1.0;  // ROS time at the last input outside lockstep
  Twist2D last_out_;
  float last_p_ = 0.0f, last_ms_ = 0.0f;
  unsigned frames_ = 0, gated_ = 0, bad_frames_ = 0, blank_frames_ = 0;
  ros::Publisher cmd_pub_, status_pub_;
  ros::Subscriber rgb_sub_, depth_sub_, sonar_sub_, manifest_sub_, cmd_sub_;
  ros::WallTimer timer_;
};

}  // namespace ekf_dqn_safety
