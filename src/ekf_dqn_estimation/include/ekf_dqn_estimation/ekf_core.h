// ROS-free EKF of a differential-drive base: state [x, y, psi, v, omega] in the map frame.
#pragma once

#include <cstdint>
#include <vector>

#include <mrpt/poses/CPosePDFGaussian.h>
#include <Eigen/Core>

#include "ekf_dqn_estimation/motion_model.h"

namespace ekf_dqn_estimation {

// Integer nanoseconds, so stamps of the lockstep protocol compare exactly.
using Stamp = std::int64_t;
Stamp secondsToStamp(double seconds);
double stampToSeconds(Stamp stamp);

enum class Status {
  kAccepted,
  kInitialized,            // first GPS fix after a reset without pose: taken as the position
  kRejectedOutlier,        // Mahalanobis distance above the sensor's gate
  kRejectedNonFinite,      // NaN or Inf in the value or its covariance
  kRejectedBadCovariance,  // negative variance or not positive definite
  kRejectedStale,          // stamp older than the filter's time
  kRejectedNumerical,      // the update would have made the state non-finite
};
const char* toString(Status status);
inline bool accepted(Status s) { return s == Status::kAccepted || s == Status::kInitialized; }

// Random-walk process noise, as spectral densities (unit^2 / s) so that the result
// does not depend on how a tick is split into predictions.
struct ProcessNoise {
  double x = 1e-4;
  double y = 1e-4;
  double yaw = 1e-4;
  double v = 1e-2;
  double omega = 1e-2;
  // Constant-velocity model (no command): the twist also absorbs the accelerations the
  // command would have explained, so it wanders faster.
  double v_without_command = 0.1;
  double omega_without_command = 0.3;
};

// When the held command drives the velocity states; otherwise the motion model is
// constant velocity (v, omega from the state).
enum class CommandUse {
  kNever,
  kAlways,      // a zero command until the first one arrives (lockstep: one every tick)
  kWhileFresh,  // only while the last command is at most `timeout` old
};

// The held command drives the velocity states. v_sigma, omega_sigma: how far the
// base's actual twist may be from the command (slip, controller error), injected
// scaled by the blend factor before the pose is integrated.
struct CommandModel {
  CommandUse use = CommandUse::kWhileFresh;
  double timeout = 0.5;        // s of message time a command stays fresh (kWhileFresh)
  double time_constant = 0.0;  // s; 0 = the base reaches the command within the step
  double v_sigma = 0.05;       // m/s
  double omega_sigma = 0.05;   // rad/s
};

struct EkfConfig {
  ProcessNoise process_noise;
  CommandModel command;
  double min_variance = 1e-9;  // floor of every variance, in the state and in R
  // Squared Mahalanobis gates (chi-square quantiles of the measurement dimension).
  double gps_gate = 13.82;        // 2 dof, 99.9 %
  double imu_gate = 13.82;        // yaw + yaw rate, 2 dof
  double imu_rate_gate = 10.83;   // yaw rate alone (no orientation), 1 dof
  double odom_gate = 13.82;       // v + omega, 2 dof
  double odom_gate_1dof = 10.83;  // v or omega alone, 1 dof
  // After this many GPS fixes in a row fail the gate, the estimate is the one that is
  // wrong (a collision shoved the base, a bad initial pose): take the next fix as the
  // position, as after a reset. 0 = never.
  int gps_reinit_after = 10;
  // Prior used by reset() without a pose; the first GPS fix then sets x, y.
  Eigen::Vector3d initial_pose = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_sigma = Eigen::Vector3d(10.0, 10.0, 3.14159);
  Eigen::Vector2d initial_twist_sigma = Eigen::Vector2d(0.5, 0.5);
};

struct GpsMeasurement {
  Stamp stamp = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // east, north in map (m)
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  // Antenna (gps_link) in base_link, planar part: the fix is where the antenna is.
  Eigen::Vector2d antenna = Eigen::Vector2d::Zero();
};

struct ImuMeasurement {
  Stamp stamp = 0;
  bool has_yaw_rate = true;
  double yaw_rate = 0.0;
  double yaw_rate_variance = 1.0;
  bool has_yaw = false;
  double yaw = 0.0;
  double yaw_variance = 1.0;
};

struct OdomTwistMeasurement {
  Stamp stamp = 0;
  Eigen::Vector2d twist = Eigen::Vector2d::Zero();  // v, omega in base_link
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  bool use_v = true;
  bool use_omega = true;
};

struct PredictedEstimate {
  int horizon = 0;
  Stamp stamp = 0;
  StateVector x = StateVector::Zero();
  StateMatrix P = StateMatrix::Identity();
};

class EkfCore {
 public:
  explicit EkfCore(const EkfConfig& config = EkfConfig());

  // Back to the configured prior at time t; the next GPS fix initialises x, y.
  void reset(Stamp t);
  // Start from a known pose (and optionally twist). Rejected if not finite / not PD.
  Status reset(Stamp t, const mrpt::poses::CPosePDFGaussian& pose,
               const Eigen::Vector2d& twist = Eigen::Vector2d::Zero());

  // The command applied from `stamp` on (default: the filter's current time).
  void setCommand(const Command& command) { setCommand(command, stamp_); }
  void setCommand(const Command& command, Stamp stamp);
  const Command& command() const { return command_; }
  // Whether the held command drives the motion model at time t (CommandModel::use).
  bool commandActive(Stamp t) const;

  Status predictTo(Stamp t);
  Status update(const GpsMeasurement& m);
  Status update(const ImuMeasurement& m);
  Status update(const OdomTwistMeasurement& m);

  // States at t + i * period, i = 1..steps, holding the current command.
  std::vector<PredictedEstimate> predictAhead(int steps, double period) const;

  const mrpt::poses::CPosePDFGaussian& pose() const { return pose_; }
  const Eigen::Vector2d& twist() const { return twist_; }
  const Eigen::Matrix2d& twistCovariance() const { return twist_cov_; }
  StateVector state() const;
  StateMatrix covariance() const;
  Stamp stamp() const { return stamp_; }
  bool awaitingFirstFix() const { return awaiting_first_fix_; }
  const EkfConfig& config() const { return config_; }

  // One prediction step of (x, P) over dt, with the held command or constant velocity.
  void propagateCovariance(StateVector& x, StateMatrix& P, double dt, bool with_command) const;
  void propagateCovariance(StateVector& x, StateMatrix& P, double dt) const {
    propagateCovariance(x, P, dt, commandActive(stamp_));
  }

 private:
  Status predictSegment(Stamp t, bool with_command);
  template <int M>
  Status correct(const Eigen::Matrix<double, M, 1>& innovation,
                 const Eigen::Matrix<double, M, kStateDim>& H, const Eigen::Matrix<double, M, M>& R,
                 double gate);
  void store(const StateVector& x, const StateMatrix& P);
  void conditionCovariance(StateMatrix& P) const;
  Status initializeFromFix(const GpsMeasurement& m, const Eigen::Matrix2d& R);

  EkfConfig config_;
  // The pose part lives in an MRPT pose PDF (mean + 3x3 covariance) so that frame
  // changes and ROS conversion use MRPT; the twist and its cross-covariance sit beside it.
  mrpt::poses::CPosePDFGaussian pose_;
  Eigen::Vector2d twist_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d twist_cov_ = Eigen::Matrix2d::Identity();
  Eigen::Matrix<double, 3, 2> cross_cov_ = Eigen::Matrix<double, 3, 2>::Zero();
  Command command_;
  Stamp command_stamp_ = 0;
  bool has_command_ = false;
  Stamp stamp_ = 0;
  bool awaiting_first_fix_ = true;
  int gps_outliers_in_row_ = 0;
};

}  // namespace ekf_dqn_estimation
