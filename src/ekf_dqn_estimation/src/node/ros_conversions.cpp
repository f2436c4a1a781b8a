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

namespace {

Eigen::Matrix3d matrix3(const boost::array<double, 9>& c) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(c.data());
}

void setMatrix3(const Eigen::Matrix3d& m, boost::array<double, 9>& c) {
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(c.data()) = m;
}

// The message as base_link would report it (REP-145: data in header.frame_id).
sensor_msgs::Imu imuInBase(const sensor_msgs::Imu& msg, const SensorMount& mount) {
  ImuReading r;
  const auto& q = msg.orientation;
  r.orientation = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
  r.angular_velocity << msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z;
  r.linear_acceleration << msg.linear_acceleration.x, msg.linear_acceleration.y,
      msg.linear_acceleration.z;
  r.orientation_covariance = matrix3(msg.orientation_covariance);
  r.angular_velocity_covariance = matrix3(msg.angular_velocity_covariance);
  r.linear_acceleration_covariance = matrix3(msg.linear_acceleration_covariance);
  const ImuReading b = ekf_dqn_estimation::imuInBase(r, mount);
  sensor_msgs::Imu out = msg;
  if (validQuaternion(msg.orientation)) {
    out.orientation.x = b.orientation.x();
    out.orientation.y = b.orientation.y();
    out.orientation.z = b.orientation.z();
    out.orientation.w = b.orientation.w();
  }
  out.angular_velocity.x = b.angular_velocity.x();
  out.angular_velocity.y = b.angular_velocity.y();
  out.angular_velocity.z = b.angular_velocity.z();
  out.linear_acceleration.x = b.linear_acceleration.x();
  out.linear_acceleration.y = b.linear_acceleration.y();
  out.linear_acceleration.z = b.linear_acceleration.z();
  // -1 in element 0 means "no estimate" (REP-145) and is kept as the flag it is.
  if (msg.orientation_covariance[0] != -1.0) {
    setMatrix3(b.orientation_covariance, out.orientation_covariance);
  }
  if (msg.angular_velocity_covariance[0] != -1.0) {
    setMatrix3(b.angular_velocity_covariance, out.angular_velocity_covariance);
  }
  if (msg.linear_acceleration_covariance[0] != -1.0) {
    setMatrix3(b.linear_acceleration_covariance, out.linear_acceleration_covariance);
  }
  return out;
}

}  // namespace

ImuMeasurement toMeasurement(const sensor_msgs::Imu& sensor_msg, const SensorOverrides& o,
                             const SensorMount& mount) {
  const bool rotated = !mount.identityRotation();
  const sensor_msgs::Imu& msg = rotated ? imuInBase(sensor_msg, mount) : sensor_msg;
  ImuMeasurement m;
  m.has_yaw_rate = o.use_imu_yaw_rate;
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
  m.use_v = o.use_odom_v;
  m.use_omega = o.use_odom_omega;
  return m;
}

nav_msgs::Odometry odomInBase(const nav_msgs::Odometry& msg, const SensorMount& child) {
  nav_msgs::Odometry out = msg;
  const auto& tw = msg.twist.twist;
  Vector6d twist;
  twist << tw.linear.x, tw.linear.y, tw.linear.z, tw.angular.x, tw.angular.y, tw.angular.z;
  const Matrix6d cov =
      Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(msg.twist.covariance.data());
  Vector6d b;
  Matrix6d bcov;
  twistInBase(twist, cov, child, &b, &bcov);
  out.twist.twist.linear.x = b(0);
  out.twist.twist.linear.y = b(1);
  out.twist.twist.linear.z = b(2);
  out.twist.twist.angular.x = b(3);
  out.twist.twist.angular.y = b(4);
  out.twist.twist.angular.z = b(5);
  Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(out.twist.covariance.data()) = bcov;
  // odom <- base = odom <- child * child <- base.
  const auto& q = msg.pose.pose.orientation;
  if (validQuaternion(q)) {
    const Eigen::Quaterniond q_oc = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
    const Eigen::Quaterniond q_cb = child.rotation.normalized().conjugate();
    const Eigen::Vector3d p_oc(msg.pose.pose.position.x, msg.pose.pose.position.y,
                               msg.pose.pose.position.z);
    const Eigen::Vector3d p_ob = p_oc + q_oc * (q_cb * -child.translation);
    const Eigen::Quaterniond q_ob = (q_oc * q_cb).normalized();
    out.pose.pose.position.x = p_ob.x();
    out.pose.pose.position.y = p_ob.y();
    out.pose.pose.position.z = p_ob.z();
    out.pose.pose.orientation.x = q_ob.x();
    out.pose.pose.orientation.y = q_ob.y();
    out.pose.pose.orientation.z = q_ob.z();
    out.pose.pose.orientation.w = q_ob.w();
  }
  return out;
}

sensor_msgs::NavSatFix toFix(const GeoDatum& datum, const ros::Time& stamp,
                             const std::string& frame) {
  sensor_msgs::NavSatFix f;
  f.header.stamp = stamp;
  f.header.frame_id = frame;
  f.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
  f.latitude = datum.latitude;
  f.longitude = datum.longitude;
  f.altitude = datum.altitude;
  f.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN;
  return f;
}

Command toCommand(const geometry_msgs::TwistStamped& msg) {
  return Command{msg.twist.linear.x, msg.twist.angular.z};
}

bool validQuaternion(const geometry_msgs::Quaternion& q) {
  return isUnitQuaternion(q.x, q.y, q.z, q.w);
}

namespace {

FieldCheck& checkQuaternion(FieldCheck& c, const std::string& name,
                            const geometry_msgs::Quaternion& q) {
  return c.unitQuaternion(name, q.x, q.y, q.z, q.w);
}

FieldCheck& checkPoint(FieldCheck& c, const std::string& name, const geometry_msgs::Point& p) {
  return c.finite({{name + ".x", p.x}, {name + ".y", p.y}, {name + ".z", p.z}});
}

FieldCheck& checkVector(FieldCheck& c, const std::string& name, const geometry_msgs::Vector3& v,
                        bool all_axes) {
  if (all_axes) {
    c.finite({{name + ".x", v.x}, {name + ".y", v.y}});
  }
  return c.finite({{name + ".z", v.z}});
}

}  // namespace

std::string odomPoseProblem(const nav_msgs::Odometry& msg) {
  FieldCheck c;
  checkPoint(c, "pose.pose.position", msg.pose.pose.position);
  checkQuaternion(c, "pose.pose.orientation", msg.pose.pose.orientation);
  return c.describe();
}

std::string odomTwistProblem(const nav_msgs::Odometry& msg, const SensorOverrides& o, bool moved) {
  FieldCheck c;
  const auto& tw = msg.twist.twist;
  const auto& cov = msg.twist.covariance;
  if (moved) {
    checkVector(c, "twist.twist.linear", tw.linear, true);
    checkVector(c, "twist.twist.angular", tw.angular, true);
    c.finiteEntries("twist.covariance", cov.data(), cov.size());
    return c.describe();
  }
  if (o.use_odom_v) {
    c.finite({{"twist.twist.linear.x", tw.linear.x}});
  }
  if (o.use_odom_omega) {
    c.finite({{"twist.twist.angular.z", tw.angular.z}});
  }
  // Row-major 6x6: vx 0, wz 35, their cross terms 5 and 30 (dropped with an override).
  const bool overridden = o.odom_v_sigma > 0.0 || o.odom_omega_sigma > 0.0;
  if (o.use_odom_v && o.odom_v_sigma <= 0.0) {
    c.finiteEntries("twist.covariance", cov.data(), cov.size(), {0});
  }
  if (o.use_odom_omega && o.odom_omega_sigma <= 0.0) {
    c.finiteEntries("twist.covariance", cov.data(), cov.size(), {35});
  }
  if (o.use_odom_v && o.use_odom_omega && !overridden) {
    c.finiteEntries("twist.covariance", cov.data(), cov.size(), {5, 30});
  }
  return c.describe();
}

std::string imuProblem(const sensor_msgs::Imu& msg, const SensorOverrides& o, bool rotated) {
  FieldCheck c;
  if (o.use_imu_yaw_rate) {
    checkVector(c, "angular_velocity", msg.angular_velocity, rotated);
    const auto& cov = msg.angular_velocity_covariance;
    if (rotated && cov[0] != -1.0) {
      c.finiteEntries("angular_velocity_covariance", cov.data(), cov.size());
    } else if (o.gyro_sigma <= 0.0) {
      c.finiteEntries("angular_velocity_covariance", cov.data(), cov.size(), {8});
    }
  }
  // orientation_covariance[0] == -1 is REP-145's "no orientation": then nothing of it is read.
  const auto& ocov = msg.orientation_covariance;
  if (o.use_imu_yaw && ocov[0] != -1.0) {
    checkQuaternion(c, "orientation", msg.orientation);
    if (rotated) {
      c.finiteEntries("orientation_covariance", ocov.data(), ocov.size());
    } else if (o.yaw_sigma <= 0.0) {
      c.finiteEntries("orientation_covariance", ocov.data(), ocov.size(), {0, 8});
    } else {
      c.finiteEntries("orientation_covariance", ocov.data(), ocov.size(), {0});  // the flag
    }
  }
  return c.describe();
}

std::string gpsProblem(const sensor_msgs::NavSatFix& msg, const SensorOverrides& o) {
  FieldCheck c;
  c.finite({{"latitude", msg.latitude}, {"longitude", msg.longitude}, {"altitude", msg.altitude}});
  if (o.gps_sigma <= 0.0 &&
      msg.position_covariance_type != sensor_msgs::NavSatFix::COVARIANCE_TYPE_UNKNOWN) {
    const auto& cov = msg.position_covariance;
    c.finiteEntries("position_covariance", cov.data(), cov.size(), {0, 1, 3, 4});
  }
  return c.describe();
}

std::string poseProblem(const geometry_msgs::PoseWithCovariance& msg, const std::string& prefix) {
  FieldCheck c;
  checkPoint(c, prefix + "pose.position", msg.pose.position);
  checkQuaternion(c, prefix + "pose.orientation", msg.pose.orientation);
  c.finiteEntries(prefix + "covariance", msg.covariance.data(), msg.covariance.size());
  return c.describe();
}

std::string commandProblem(const geometry_msgs::TwistStamped& msg) {
  FieldCheck c;
  c.finite({{"twist.linear.x", msg.twist.linear.x}, {"twist.angular.z", msg.twist.angular.z}});
  return c.describe();
}

std::string transformProblem(const geometry_msgs::TransformStamped& t) {
  FieldCheck c;
  const auto& tr = t.transform.translation;
  c.finite({{"translation.x", tr.x}, {"translation.y", tr.y}, {"translation.z", tr.z}});
  checkQuaternion(c, "rotation", t.transform.rotation);
  return c.describe();
}

std::optional<mrpt::math::TPose3D> toPose(const geometry_msgs::Pose& msg) {
  const auto& position = msg.position;
  if (!validQuaternion(msg.orientation) || !std::isfinite(position.x) ||
      !std::isfinite(position.y) || !std::isfinite(position.z)) {
    return std::nullopt;
  }
  geometry_msgs::Pose p = msg;
  p.orientation = normalised(msg.orientation);
  return mrpt::ros1bridge::fromROS(p).asTPose();
}

std::optional<mrpt::poses::CPosePDFGaussian> toPosePdf(
    const geometry_msgs::PoseWithCovariance& msg) {
  if (!poseProblem(msg, "").empty()) {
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

ekf_dqn_msgs::StatePrediction toPrediction(const EkfCore& core,
                                           const std::vector<PredictedEstimate>& ahead,
                                           double period, const std::string& frame,
                                           const std::string& child_frame) {
  ekf_dqn_msgs::StatePrediction p;
  p.header.stamp = toRosTime(core.stamp());
  p.header.frame_id = frame;
  p.child_frame_id = child_frame;
  p.period = period;
  // Zero when the motion model runs without a command (constant velocity).
  const Command held = core.commandActive(core.stamp()) ? core.command() : Command();
  p.command.linear.x = held.v;
  p.command.angular.z = held.omega;
  for (const PredictedEstimate& e : ahead) {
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
