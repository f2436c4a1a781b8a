#include "ekf_dqn_sim/msg_conversions.h"

#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <cstring>

namespace ekf_dqn_sim {
namespace {

geometry_msgs::Quaternion yawQuat(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw / 2.0);
  q.w = std::cos(yaw / 2.0);
  return q;
}

// Variance for the dimensions a planar sensor does not observe (REP-105 style).
constexpr double kUnobserved = 1e6;

}  // namespace

sensor_msgs::NavSatFix toNavSatFix(const GpsFix& f, const ros::Time& t) {
  sensor_msgs::NavSatFix m;
  m.header.stamp = t;
  m.header.frame_id = "gps_link";
  m.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
  m.status.service = sensor_msgs::NavSatStatus::SERVICE_GPS;
  m.latitude = f.latitude;
  m.longitude = f.longitude;
  m.altitude = f.altitude;
  m.position_covariance[0] = f.variance[0];
  m.position_covariance[4] = f.variance[1];
  m.position_covariance[8] = f.variance[2];
  m.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;
  return m;
}

sensor_msgs::Imu toImu(const ImuSample& s, const ros::Time& t) {
  sensor_msgs::Imu m;
  m.header.stamp = t;
  m.header.frame_id = "imu_link";
  m.orientation.w = 1.0;
  m.orientation_covariance[0] = -1.0;  // no orientation estimate
  m.angular_velocity.x = s.gyro[0];
  m.angular_velocity.y = s.gyro[1];
  m.angular_velocity.z = s.gyro[2];
  m.angular_velocity_covariance[0] = s.gyro_variance;
  m.angular_velocity_covariance[4] = s.gyro_variance;
  m.angular_velocity_covariance[8] = s.gyro_variance;
  m.linear_acceleration.x = s.accel[0];
  m.linear_acceleration.y = s.accel[1];
  m.linear_acceleration.z = s.accel[2];
  for (int i : {0, 4, 8}) m.linear_acceleration_covariance[i] = s.accel_variance;
  return m;
}

nav_msgs::Odometry toWheelOdom(const OdomSample& s, const ros::Time& t, const std::string& odom,
                               const std::string& base) {
  nav_msgs::Odometry m;
  m.header.stamp = t;
  m.header.frame_id = odom;
  m.child_frame_id = base;
  m.pose.pose.position.x = s.pose.x;
  m.pose.pose.position.y = s.pose.y;
  m.pose.pose.orientation = yawQuat(s.pose.theta);
  m.pose.covariance[0] = s.pose_variance[0];
  m.pose.covariance[7] = s.pose_variance[1];
  m.pose.covariance[14] = kUnobserved;
  m.pose.covariance[21] = kUnobserved;
  m.pose.covariance[28] = kUnobserved;
  m.pose.covariance[35] = s.pose_variance[2];
  m.twist.twist.linear.x = s.twist.v;
  m.twist.twist.angular.z = s.twist.omega;
  m.twist.covariance[0] = s.twist_variance[0];
  m.twist.covariance[7] = kUnobserved;
  m.twist.covariance[14] = kUnobserved;
  m.twist.covariance[21] = kUnobserved;
  m.twist.covariance[28] = kUnobserved;
  m.twist.covariance[35] = s.twist_variance[1];
  return m;
}

nav_msgs::Odometry toGroundTruth(const Pose2D& p, const BodyTwist& tw, const ros::Time& t,
                                 const std::string& map, const std::string& base) {
  nav_msgs::Odometry m;
  m.header.stamp = t;
  m.header.frame_id = map;
  m.child_frame_id = base;
  m.pose.pose.position.x = p.x;
  m.pose.pose.position.y = p.y;
  m.pose.pose.orientation = yawQuat(p.theta);
  m.twist.twist.linear.x = tw.v;
  m.twist.twist.angular.z = tw.omega;
  return m;
}

geometry_msgs::TransformStamped toOdomTf(const OdomSample& s, const ros::Time& t,
                                         const std::string& odom, const std::string& base) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = t;
  m.header.frame_id = odom;
  m.child_frame_id = base;
  m.transform.translation.x = s.pose.x;
  m.transform.translation.y = s.pose.y;
  m.transform.rotation = yawQuat(s.pose.theta);
  return m;
}

sensor_msgs::PointCloud2 toSonarCloud(const SonarScan& s, const SonarConfig& c, const ros::Time& t,
                                      const std::string& base) {
  sensor_msgs::PointCloud2 m;
  m.header.stamp = t;
  m.header.frame_id = base;
  m.height = 1;
  m.width = static_cast<uint32_t>(s.range.size());
  const char* names[4] = {"x", "y", "z", "range"};
  for (uint32_t i = 0; i < 4; ++i) {
    sensor_msgs::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    m.fields.push_back(f);
  }
  m.is_bigendian = false;
  m.point_step = 16;
  m.row_step = m.point_step * m.width;
  m.is_dense = true;
  m.data.resize(m.row_step);
  const auto& ring = p3dxSonarRing();
  for (size_t i = 0; i < s.range.size(); ++i) {
    const double r = s.range[i];
    const float p[4] = {static_cast<float>(ring[i].x + r * std::cos(ring[i].yaw)),
                        static_cast<float>(ring[i].y + r * std::sin(ring[i].yaw)),
                        static_cast<float>(c.height), static_cast<float>(r)};
    std::memcpy(&m.data[i * 16], p, sizeof(p));
  }
  return m;
}

void toImages(const RgbdFrame& f, const ros::Time& t, sensor_msgs::Image& rgb,
              sensor_msgs::Image& depth) {
  rgb.header.stamp = t;
  rgb.header.frame_id = kOpticalFrame;
  rgb.width = f.width;
  rgb.height = f.height;
  rgb.encoding = sensor_msgs::image_encodings::RGB8;
  rgb.is_bigendian = false;
  rgb.step = 3 * f.width;
  rgb.data = f.rgb;
  depth.header = rgb.header;
  depth.width = f.width;
  depth.height = f.height;
  depth.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  depth.is_bigendian = false;
  depth.step = 4 * f.width;
  depth.data.resize(f.depth.size() * sizeof(float));
  std::memcpy(depth.data.data(), f.depth.data(), depth.data.size());
}

sensor_msgs::CameraInfo toCameraInfo(const CameraConfig& c, const ros::Time& t) {
  const Intrinsics k = cameraIntrinsics(c);
  sensor_msgs::CameraInfo m;
  m.header.stamp = t;
  m.header.frame_id = kOpticalFrame;
  m.width = c.width;
  m.height = c.height;
  m.distortion_model = "plumb_bob";
  m.D.assign(5, 0.0);
  m.K = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  m.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.P = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
  return m;
}

geometry_msgs::PoseWithCovarianceStamped toInitialPose(const Pose2D& p, const SimConfig& c,
                                                       const ros::Time& t, const std::string& map) {
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header.stamp = t;
  m.header.frame_id = map;
  m.pose.pose.position.x = p.x;
  m.pose.pose.position.y = p.y;
  m.pose.pose.orientation = yawQuat(p.theta);
  m.pose.covariance[0] = c.start_sigma_xy * c.start_sigma_xy;
  m.pose.covariance[7] = c.start_sigma_xy * c.start_sigma_xy;
  m.pose.covariance[14] = kUnobserved;
  m.pose.covariance[21] = kUnobserved;
  m.pose.covariance[28] = kUnobserved;
  m.pose.covariance[35] = c.start_sigma_theta * c.start_sigma_theta;
  return m;
}

ekf_dqn_msgs::MissionStatus toStatus(const MissionState& s, const WorldConfig& w, uint32_t episode,
                                     uint32_t max_steps, const ros::Time& t,
                                     const std::string& map) {
  ekf_dqn_msgs::MissionStatus m;
  m.header.stamp = t;
  m.header.frame_id = map;
  m.episode = episode;
  m.tick = s.tick;
  m.max_steps = max_steps;
  m.next_target = s.next_target;
  m.num_targets = s.num_targets;
  m.next_target_name = s.nextTargetName(w.targets);
  m.targets_reached = s.targets_reached;
  m.target_reached = s.target_reached;
  m.distance_to_target = s.distance_to_target;
  m.progress = s.progress;
  m.collided = s.collided;
  m.hit_person = s.hit_person;
  m.done = s.done;
  m.termination = static_cast<uint8_t>(s.termination);
  m.termination_reason = s.reason;
  m.min_person_separation = s.min_person_separation;
  m.contact_speed = s.contact_speed;
  m.robot_caused_contact = s.robot_caused_contact;
  return m;
}

ekf_dqn_msgs::People toPeople(const WorldConfig& w, const std::vector<Vec2>& positions,
                              const std::vector<Vec2>& velocities, const ros::Time& t,
                              const std::string& map) {
  ekf_dqn_msgs::People m;
  m.header.stamp = t;
  m.header.frame_id = map;
  m.people.resize(w.people.size());
  for (size_t i = 0; i < w.people.size(); ++i) {
    auto& p = m.people[i];
    p.name = w.people[i].name;
    p.position.x = positions[i].x;
    p.position.y = positions[i].y;
    p.velocity.x = velocities[i].x;
    p.velocity.y = velocities[i].y;
    p.radius = w.people[i].radius;
    p.height = w.people[i].height;
  }
  return m;
}

}  // namespace ekf_dqn_sim
