// ROS messages <-> ekf_core types. The only place that knows both.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <ekf_dqn_msgs/StatePrediction.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <mrpt/math/TPose3D.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>

#include "ekf_dqn_estimation/ekf_core.h"
#include "ekf_dqn_estimation/geo_datum.h"
#include "ekf_dqn_estimation/input_checks.h"
#include "ekf_dqn_estimation/sensor_mount.h"

namespace ekf_dqn_estimation {

// Per-sensor overrides from the config: a sigma > 0 replaces the message's covariance.
struct SensorOverrides {
  double gps_sigma = 0.0;
  double gps_sigma_if_unknown = 1.0;  // when the fix says COVARIANCE_TYPE_UNKNOWN
  double gyro_sigma = 0.0;
  double yaw_sigma = 0.0;
  bool use_imu_yaw = true;
  bool use_imu_yaw_rate = true;
  double odom_v_sigma = 0.0;
  double odom_omega_sigma = 0.0;
  bool use_odom_v = true;
  bool use_odom_omega = true;
};

Stamp toStamp(const ros::Time& t);
ros::Time toRosTime(Stamp t);

// nullopt with a reason when the message carries no usable measurement (no fix).
std::optional<GpsMeasurement> toMeasurement(const sensor_msgs::NavSatFix& msg,
                                            const GeoDatum& datum, const SensorOverrides& o,
                                            std::string* reason);
// `mount`: imu frame (header.frame_id) in base_link.
ImuMeasurement toMeasurement(const sensor_msgs::Imu& msg, const SensorOverrides& o,
                             const SensorMount& mount = SensorMount());
OdomTwistMeasurement toMeasurement(const nav_msgs::Odometry& msg, const SensorOverrides& o);
// The odometry of base_link when the message's child_frame_id is another frame on the base
// (`child`: that frame in base_link): twist, its covariance and the odom pose moved.
nav_msgs::Odometry odomInBase(const nav_msgs::Odometry& msg, const SensorMount& child);
// The datum as a fix (latched on ekf/datum).
sensor_msgs::NavSatFix toFix(const GeoDatum& datum, const ros::Time& stamp,
                             const std::string& frame);
Command toCommand(const geometry_msgs::TwistStamped& msg);
// A finite quaternion of unit length within kQuaternionTolerance (MRPT throws on others).
bool validQuaternion(const geometry_msgs::Quaternion& q);
// nullopt when the orientation is not a valid quaternion (e.g. a default-constructed
// message) or the position is not finite; the quaternion is normalised before it reaches MRPT.
std::optional<mrpt::math::TPose3D> toPose(const geometry_msgs::Pose& msg);
// The planar part (x, y, yaw) of a pose with covariance; nullopt as toPose.
std::optional<mrpt::poses::CPosePDFGaussian> toPosePdf(
    const geometry_msgs::PoseWithCovariance& msg);

// Every field of an input that the node reads, checked before any of it reaches the filter
// (input_checks.h): the problems, each naming its message field ("" = usable).
// wheel_odom: its pose (odom -> base_link, for map -> odom) and its twist are used apart.
std::string odomPoseProblem(const nav_msgs::Odometry& msg);
// `moved`: child_frame_id is not base_link, so all six twist components and the whole
// covariance are read to move it.
std::string odomTwistProblem(const nav_msgs::Odometry& msg, const SensorOverrides& o, bool moved);
// `rotated`: header.frame_id is rotated against base_link (all three axes are read).
// linear_acceleration is never used by the filter and not checked.
std::string imuProblem(const sensor_msgs::Imu& msg, const SensorOverrides& o, bool rotated);
std::string gpsProblem(const sensor_msgs::NavSatFix& msg, const SensorOverrides& o);
// initialpose, ekf/reset: position, orientation, the whole covariance; `prefix` e.g. "pose.".
std::string poseProblem(const geometry_msgs::PoseWithCovariance& msg, const std::string& prefix);
std::string commandProblem(const geometry_msgs::TwistStamped& msg);
// Output guard of /tf: translation and rotation finite.
std::string transformProblem(const geometry_msgs::TransformStamped& t);

geometry_msgs::PoseWithCovariance toPoseMsg(const StateVector& x, const StateMatrix& P);
geometry_msgs::TwistWithCovariance toTwistMsg(const StateVector& x, const StateMatrix& P);

nav_msgs::Odometry toOdometry(const EkfCore& core, const std::string& frame,
                              const std::string& child_frame);
// `ahead`: core.predictAhead(P, period).
ekf_dqn_msgs::StatePrediction toPrediction(const EkfCore& core,
                                           const std::vector<PredictedEstimate>& ahead,
                                           double period, const std::string& frame,
                                           const std::string& child_frame);
// map -> odom such that map -> odom -> base_link equals the EKF pose.
geometry_msgs::TransformStamped mapToOdom(const EkfCore& core, const mrpt::math::TPose3D& odom_base,
                                          const std::string& map_frame,
                                          const std::string& odom_frame);

}  // namespace ekf_dqn_estimation
