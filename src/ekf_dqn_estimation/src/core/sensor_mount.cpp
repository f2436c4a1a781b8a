#include "ekf_dqn_estimation/sensor_mount.h"

namespace ekf_dqn_estimation {

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}
}  // namespace

bool SensorMount::identityRotation() const {
  return rotation.x() == 0.0 && rotation.y() == 0.0 && rotation.z() == 0.0 &&
         std::abs(rotation.w()) == 1.0;
}

ImuReading imuInBase(const ImuReading& in, const SensorMount& mount) {
  if (mount.identityRotation()) {
    return in;
  }
  const Eigen::Matrix3d R = mount.rotation.normalized().toRotationMatrix();
  ImuReading out;
  // world<-base = world<-sensor * sensor<-base.
  out.orientation = (in.orientation * mount.rotation.normalized().conjugate()).normalized();
  out.angular_velocity = R * in.angular_velocity;
  out.linear_acceleration = R * in.linear_acceleration;
  out.orientation_covariance = R * in.orientation_covariance * R.transpose();
  out.angular_velocity_covariance = R * in.angular_velocity_covariance * R.transpose();
  out.linear_acceleration_covariance = R * in.linear_acceleration_covariance * R.transpose();
  return out;
}

void twistInBase(const Vector6d& twist, const Matrix6d& covariance, const SensorMount& mount,
                 Vector6d* base_twist, Matrix6d* base_covariance) {
  // Rigid body: v_base = R v + t x (R w) (the base origin sits at -t from the frame's).
  const Eigen::Matrix3d R = mount.rotation.normalized().toRotationMatrix();
  Matrix6d A = Matrix6d::Zero();
  A.topLeftCorner<3, 3>() = R;
  A.topRightCorner<3, 3>() = skew(mount.translation) * R;
  A.bottomRightCorner<3, 3>() = R;
  *base_twist = A * twist;
  *base_covariance = A * covariance * A.transpose();
}

}  // namespace ekf_dqn_estimation
