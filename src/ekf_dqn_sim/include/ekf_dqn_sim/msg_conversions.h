// Core outputs -> ROS messages. Pure functions, no node state.
#pragma once

#include <ekf_dqn_msgs/MissionStatus.h>
#include <ekf_dqn_msgs/People.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/PointCloud2.h>

#include <string>

#include "ekf_dqn_sim/simulator.h"

namespace ekf_dqn_sim {

sensor_msgs::NavSatFix toNavSatFix(const GpsFix& f, const ros::Time& t);
sensor_msgs::Imu toImu(const ImuSample& s, const ros::Time& t);
nav_msgs::Odometry toWheelOdom(const OdomSample& s, const ros::Time& t, const std::string& odom,
                               const std::string& base);
nav_msgs::Odometry toGroundTruth(const Pose2D& p, const BodyTwist& tw, const ros::Time& t,
                                 const std::string& map, const std::string& base);
geometry_msgs::TransformStamped toOdomTf(const OdomSample& s, const ros::Time& t,
                                         const std::string& odom, const std::string& base);
// 16 points in base_link, one per sonar in ring order, fields x y z range
// (float32); the point lies on the beam at the measured range.
sensor_msgs::PointCloud2 toSonarCloud(const SonarScan& s, const SonarConfig& c, const ros::Time& t,
                                      const std::string& base);
void toImages(const RgbdFrame& f, const ros::Time& t, sensor_msgs::Image& rgb,
              sensor_msgs::Image& depth);
sensor_msgs::CameraInfo toCameraInfo(const CameraConfig& c, const ros::Time& t);
geometry_msgs::PoseWithCovarianceStamped toInitialPose(const Pose2D& p, const SimConfig& c,
                                                       const ros::Time& t, const std::string& map);
ekf_dqn_msgs::MissionStatus toStatus(const MissionState& m, const WorldConfig& w, uint32_t episode,
                                     uint32_t max_steps, const ros::Time& t,
                                     const std::string& map);
// Ground truth of every person (ground_truth/people), in world-file order.
ekf_dqn_msgs::People toPeople(const WorldConfig& w, const std::vector<Vec2>& positions,
                              const std::vector<Vec2>& velocities, const ros::Time& t,
                              const std::string& map);

constexpr const char* kOpticalFrame = "camera_optical_frame";

}  // namespace ekf_dqn_sim
