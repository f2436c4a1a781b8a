// Sensor data from the sensor's own frame into base_link (REP-105, REP-145), given where
// the sensor is mounted. ROS-free: the node looks the mount up in tf2.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ekf_dqn_estimation {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The sensor frame in base_link: p_base = rotation * p_sensor + translation.
struct SensorMount {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  // Exactly the identity rotation: the data can be used as it is, bit for bit.
  bool identityRotation() const;
};

struct ImuReading {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // sensor frame in world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();
  Eigen::Matrix3d orientation_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d angular_velocity_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d linear_acceleration_covariance = Eigen::Matrix3d::Zero();
};

// The same reading as base_link would report it: orientation of base_link in the world,
// rates and accelerations on base_link's axes, covariances rotated alike. The lever arm
// is ignored for the acceleration (the EKF has no acceleration state).
ImuReading imuInBase(const ImuReading& in_sensor, const SensorMount& mount);

// Twist [vx vy vz wx wy wz] of a frame rigidly mounted on the base (its own axes) to the
// twist of base_link's origin on base_link's axes, with the covariance mapped alike.
void twistInBase(const Vector6d& twist, const Matrix6d& covariance, const SensorMount& mount,
                 Vector6d* base_twist, Matrix6d* base_covariance);

}  // namespace ekf_dqn_estimation
