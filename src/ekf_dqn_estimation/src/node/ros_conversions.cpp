#include "ros_conversions.h"

#include <cmath>
#include <limits>

#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/ros1bridge/pose.h>

namespace ekf_dqn_estimation {

namespace {

double variance(double message_variance, double override_sigma) {
  return override_sigma > 0.0 ? override_sigma * override_sigma : message_variance;
}

mrpt::poses::CPosePDFGaussian posePdf(const StateVector& x, const StateMatrix& P) {
  mrpt::poses::CPosePDFGaussian pdf;
  pdf.mean = mrpt::poses::CPose2D(x(kX), x(kY), x(kYaw));
  pdf.cov.asEigen() = P.topLeftCorner<3, 3>();
  return pdf;
}

geometry_msgs::Quaternion normalised(const geometry_msgs::Quaternion& q) {
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  geometry_msgs::Quaternion out;
  out.x = q.x / n;
  out.y = q.y / n;
  out.z = q.z / n;
  out.w = q.w / n;
  return out;
}

// The base is planar: z, roll, pitch and their rates are known to be ~0. A small
// variance (not 0) keeps the 6x6 covariances positive definite for consumers.
constexpr double kPlanarVariance = 1e-6;

geometry_msgs::PoseWithCovariance planar(geometry_msgs::PoseWithCovariance p) {
  for (int i = 2; i < 5; ++i) {
    p.covariance[i * 6 + i] = kPlanarVariance;
  }
  return p;
}

}  // namespace

Stamp toStamp(const ros::Time& t) { return static_cast<Stamp>(t.toNSec()); }

ros::Time toRosTime(Stamp t) {
  ros::Time r;
  r.fromNSec(static_cast<uint64_t>(t));
  return r;
}

std::optional<GpsMeasurement> toMeasurement(const sensor_msgs::NavSatFix& msg,
                                            const GeoDatum& datum, const SensorOverrides& o,
                                            std::string* reason) {
  if (msg.status.status < sensor_msgs::NavSatStatus::STATUS_FIX) {
    *reason = "no fix";
    return std::nullopt;
  }
  GpsMeasurement m;
  m.stamp = toStamp(msg.header.stamp);
  if (std::isfinite(msg.latitude) && std::isfinite(msg.longitude) && std::isfinite(msg.altitude)) {
    m.position = geodeticToEnu(datum, msg.latitude, msg.longitude, msg.altitude).head<2>();
  } else {
    m.position.setConstant(std::numeric_limits<double>::quiet_NaN());  // the core rejects it
  }
  // position_covariance is ENU, row-major 3x3; the east-north block is what the EKF uses.
  const auto& c = msg.position_covariance;
  if (o.gps_sigma > 0.0) {
    m.covariance = o.gps_sigma * o.gps_sigma * Eigen::Matrix2d::Identity();
  } else if (msg.position_covariance_type == sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN) {
    m.covariance = o.gps_sigma_if_unknown * o.gps_sigma_if_unknown * Eigen::Matrix2d::Identity();
  } else {
    m.covariance << c[0], c[1], c[3], c[4];
  }
  return m;
}

ImuMeasurement toMeasurement(const sensor_msgs::Imu& msg, const SensorOverrides& o) {
  ImuMeasurement m;
  m.stamp = toStamp(msg.header.stamp);
  m.yaw_rate = msg.angular_velocity.z;
  m.yaw_rate_variance = variance(msg.angular_velocity_covariance[8], o.gyro_sigma);
  // orientation_covariance[0] == -1 is REP-145's "no orientation estimate".
  m.has_yaw = o.use_imu_yaw && msg.orientation_covariance[0] != -1.0;
  if (m.has_yaw) {
    if (validQuaternion(msg.orientation)) {
      double roll = 0.0, pitch = 0.0;
      mrpt::ros1bridge::fromROS(normalised(msg.orientation)).rpy(roll, pitch, m.yaw);
    } else {
      m.yaw = std::numeric_limits<double>::quiet_NaN();  // the core rejects it (non-finite)
    }
    m.yaw_variance = variance(msg.orientation_covariance[8], o.yaw_sigma);
  }
  return m;
}

OdomTwistMeasurement toMeasurement(const nav_msgs::Odometry& msg, const SensorOverrides& o) {
  OdomTwistMeasurement m;
  m.stamp = toStamp(msg.header.stamp);
  m.twist << msg.twist.twist.linear.x, msg.twist.twist.angular.z;
  const auto& c = msg.twist.covariance;  // row-major 6x6: vx index 0, wz index 5
  m.covariance << variance(c[0], o.odom_v_sigma), c[5], c[30], variance(c[35], o.odom_omega_sigma);
  if (o.odom_v_sigma > 0.0 || o.odom_omega_sigma > 0.0) {
    m.covariance(0, 1) = m.covariance(1, 0) = 0.0;
  }
  return m;
}

Command toCommand(const geometry_msgs::TwistStamped& msg) {
  return Command{msg.twist.linear.x, msg.twist.angular.z};
}

bool validQuaternion(const geometry_msgs::Quaternion& q) {
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) {
    return false;
  }
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return std::abs(n - 1.0) < kQuaternionTolerance;
}

std::optional<mrpt::math::TPose3D> toPose(const geometry_msgs::Pose& msg) {
  if (!validQuaternion(msg.orientation)) {
    return std::nullopt;
  }
  geometry_msgs::Pose p = msg;
  p.orientation = normalised(msg.orientation);
  return mrpt::ros1bridge::fromROS(p).asTPose();
}

std::optional<mrpt::poses::CPosePDFGaussian> toPosePdf(
    const geometry_msgs::PoseWithCovariance& msg) {
  if (!validQuaternion(msg.pose.orientation)) {
    return std::nullopt;
  }
  geometry_msgs::PoseWithCovariance p = msg;
  p.pose.orientation = normalised(msg.pose.orientation);
  return mrpt::poses::CPosePDFGaussian(mrpt::ros1bridge::fromROS(p));
}

geometry_msgs::PoseWithCovariance toPoseMsg(const StateVector& x, const StateMatrix& P) {
  return planar(mrpt::ros1bridge::toROS(posePdf(x, P)));
}

geometry_msgs::TwistWithCovariance toTwistMsg(const StateVector& x, const StateMatrix& P) {
  geometry_msgs::TwistWithCovariance t;
  t.twist.linear.x = x(kV);
  t.twist.angular.z = x(kOmega);
  for (int i = 1; i < 5; ++i) {
    t.covariance[i * 6 + i] = kPlanarVariance;
  }
  t.covariance[0] = P(kV, kV);
  t.covariance[5] = t.covariance[30] = P(kV, kOmega);
  t.covariance[35] = P(kOmega, kOmega);
  return t;
}

nav_msgs::Odometry toOdometry(const EkfCore& core, const std::string& frame,
                              const std::string& child_frame) {
  nav_msgs::Odometry odom;
  odom.header.stamp = toRosTime(core.stamp());
  odom.header.frame_id = frame;
  odom.child_frame_id = child_frame;
  odom.pose = planar(mrpt::ros1bridge::toROS(core.pose()));
  odom.twist = toTwistMsg(core.state(), core.covariance());
  return odom;
}

ekf_dqn_msgs::StatePrediction toPrediction(const EkfCore& core, int steps, double period,
                                           const std::string& frame,
                                           const std::string& child_frame) {
  ekf_dqn_msgs::StatePrediction p;
  p.header.stamp = toRosTime(core.stamp());
  p.header.frame_id = frame;
  p.child_frame_id = child_frame;
  p.period = period;
  p.command.linear.x = core.command().v;
  p.command.angular.z = core.command().omega;
  for (const PredictedEstimate& e : core.predictAhead(steps, period)) {
    ekf_dqn_msgs::PredictedState s;
    s.horizon = static_cast<uint32_t>(e.horizon);
    s.stamp = toRosTime(e.stamp);
    s.pose = toPoseMsg(e.x, e.P);
    s.twist = toTwistMsg(e.x, e.P);
    p.states.push_back(s);
  }
  return p;
}

geometry_msgs::TransformStamped mapToOdom(const EkfCore& core, const mrpt::math::TPose3D& odom_base,
                                          const std::string& map_frame,
                                          const std::string& odom_frame) {
  const mrpt::poses::CPose3D map_base(core.pose().mean);
  const mrpt::poses::CPose3D map_odom = map_base + (-mrpt::poses::CPose3D(odom_base));
  const tf2::Transform tf = mrpt::ros1bridge::toROS_tfTransform(map_odom);
  geometry_msgs::TransformStamped out;
  out.header.stamp = toRosTime(core.stamp());
  out.header.frame_id = map_frame;
  out.child_frame_id = odom_frame;
  out.transform.translation.x = tf.getOrigin().x();
  out.transform.translation.y = tf.getOrigin().y();
  out.transform.translation.z = tf.getOrigin().z();
  out.transform.rotation.x = tf.getRotation().x();
  out.transform.rotation.y = tf.getRotation().y();
  out.transform.rotation.z = tf.getRotation().z();
  out.transform.rotation.w = tf.getRotation().w();
  return out;
}

}  // namespace ekf_dqn_estimation
