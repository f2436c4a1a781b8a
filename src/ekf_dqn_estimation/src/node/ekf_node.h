// Thin ROS wrapper around EkfCore: parameters, topics, lockstep assembly, diagnostics.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ekf_dqn_common/strict_params.h>
#include <ekf_dqn_msgs/MissionStatus.h>
#include <ekf_dqn_msgs/ResetFilter.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <tf2_ros/transform_broadcaster.h>

#include "datum_publisher.h"
#include "ekf_dqn_estimation/command_limits.h"
#include "ekf_dqn_estimation/ekf_core.h"
#include "ekf_dqn_estimation/lockstep_assembler.h"
#include "ekf_dqn_estimation/reorder_buffer.h"
#include "ekf_dqn_estimation/time_guard.h"
#include "ros_conversions.h"
#include "sensor_frames.h"

namespace ekf_dqn_estimation {

constexpr const char* kBadQuaternion = "orientation is not a finite unit quaternion";

// Names of the counters_ entries (inputs, then cmd_vel), as in the diagnostics.
extern const char* const kCounterNames[];

struct SensorCounters {
  std::uint64_t received = 0;
  std::uint64_t accepted = 0;
  std::uint64_t outlier = 0;
  std::uint64_t invalid = 0;  // non-finite, bad covariance, no fix, numerical
  std::uint64_t stale = 0;
  std::uint64_t duplicate = 0;  // cmd_vel only: a second command for one stamp
  std::uint64_t future = 0;     // event mode: stamped ahead of the clock
  std::uint64_t no_tf = 0;      // no transform from its frame to base_link
  void count(Status s);
};

class EkfNode {
 public:
  EkfNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  enum class Mode { kLockstep, kEvent };
  static constexpr int kCommandCounter = kInputCount;  // counters_ index of cmd_vel

  void loadParameters();
  void loadSensorParameters(ekf_dqn_common::StrictParams& p, EkfConfig& c);
  void subscribe();
  template <class M>
  void subscribeGuarded(const std::string& topic, int counter,
                        void (EkfNode::*callback)(const boost::shared_ptr<const M>&));
  void callbackFailed(int counter, const std::string& topic, const std::exception& e);

  void onGps(const sensor_msgs::NavSatFixConstPtr& msg);
  void onImu(const sensor_msgs::ImuConstPtr& msg);
  void onOdom(const nav_msgs::OdometryConstPtr& msg);
  void onCommand(const geometry_msgs::TwistStampedConstPtr& msg);
  void onStatus(const ekf_dqn_msgs::MissionStatusConstPtr& msg);
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStampedConstPtr& msg);
  bool onReset(ekf_dqn_msgs::ResetFilter::Request& req, ekf_dqn_msgs::ResetFilter::Response& res);
  void resetFilter(const ekf_dqn_msgs::ResetFilter::Request& req,
                   ekf_dqn_msgs::ResetFilter::Response& res);
  void onDiagnosticsTimer(const ros::WallTimerEvent& event);
  void onPublishTimer(const ros::TimerEvent& event);

  // Lockstep: the slot of a stamp, or nullptr (counted stale) when that tick is done.
  TickInputs* lockstepSlot(Input input, const ros::Time& stamp);
  void processReadyTicks();
  void applyTick(const ReadyTick& tick);
  // Event mode: measurements and commands go through the reorder buffer.
  void enqueue(TimedEvent e);
  void drainEvents(bool flush);
  void applyEvent(const TimedEvent& e);
  void onFlushTimer(const ros::WallTimerEvent& event);
  void ensureStarted(Stamp t);
  // Event mode: counts the message received; false (counted) when it is future-stamped.
  bool admitEvent(int counter, const ros::Time& stamp);
  void checkClock();
  // The sensor frame's mount in base_link; nullopt counted as no_tf.
  std::optional<SensorMount> mountOf(int counter, const std::string& frame);

  void record(int counter, Status s);
  void reject(int counter, const std::string& reason);  // counted invalid, warned
  void warnThrottled(int counter, const std::string& text);
  void publishEstimate(bool with_tf = true);
  // Counts and logs (throttled) an output withheld because it is not finite.
  void suppressOutput(const std::string& what);
  void publishDiagnostics();

  Mode mode_ = Mode::kLockstep;
  EkfCore core_;
  LockstepAssembler assembler_;
  ReorderBuffer reorder_;
  double reorder_window_ = 0.05;
  double flush_timeout_ = 0.05;  // wall s without input before the window is flushed
  ros::WallTime last_event_wall_;
  std::string name_;  // this node's resolved name, for log messages
  DatumPublisher datum_;
  std::unique_ptr<SensorFrames> frames_;
  DriveLimits limits_;
  TimeGuard time_guard_;
  SensorOverrides overrides_;
  std::array<bool, kInputCount> enabled_{};
  std::map<std::string, Input> manifest_names_;
  std::string map_frame_, odom_frame_, base_frame_;
  bool publish_tf_ = true;
  int horizon_ = 2;
  double period_ = 0.1;
  double publish_rate_ = 0.0;
  double stall_warning_ = 5.0;
  double diag_period_ = 1.0;  // wall s between diagnostics
  int queue_size_ = 100;

  std::array<SensorCounters, kInputCount + 1> counters_{};
  std::array<ros::WallTime, kInputCount + 1> last_warning_{};
  std::uint64_t published_ = 0;
  std::uint64_t manifests_ = 0;
  std::uint64_t resets_ = 0;
  std::uint64_t callback_errors_ = 0;
  std::uint64_t clock_jumps_ = 0;
  ros::WallTime last_callback_error_;
  bool started_ = false;
  Stamp last_published_ = -1;
  Stamp last_tf_stamp_ = -1;  // map -> odom goes out once per stamp
  std::uint64_t suppressed_non_finite_ = 0;
  ros::WallTime last_suppressed_warning_;
  std::optional<mrpt::math::TPose3D> odom_pose_;
  ros::WallTime last_progress_wall_;

  ros::NodeHandle nh_, pnh_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher odom_pub_, prediction_pub_, diagnostics_pub_;
  ros::ServiceServer reset_srv_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::WallTimer diagnostics_timer_;
  ros::Timer publish_timer_;
  ros::WallTimer flush_timer_;
};

}  // namespace ekf_dqn_estimation
