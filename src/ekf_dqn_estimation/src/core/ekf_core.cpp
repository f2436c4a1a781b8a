#include "ekf_dqn_estimation/ekf_core.h"

#include <cmath>

#include <mrpt/math/wrap2pi.h>
#include <Eigen/Cholesky>

namespace ekf_dqn_estimation {

namespace {

template <int M>
using Vec = Eigen::Matrix<double, M, 1>;
template <int M>
using Mat = Eigen::Matrix<double, M, M>;

// Checks a measurement before it can touch the state, and returns R symmetrised with
// its variances floored (a sensor reporting 0 variance must not make P singular).
template <int M>
Status checkMeasurement(const Vec<M>& z, const Mat<M>& cov, double min_variance, Mat<M>& R) {
  if (!z.allFinite() || !cov.allFinite()) {
    return Status::kRejectedNonFinite;
  }
  if ((cov.diagonal().array() < 0.0).any()) {
    return Status::kRejectedBadCovariance;
  }
  R = 0.5 * (cov + cov.transpose());
  R.diagonal() = R.diagonal().cwiseMax(min_variance);
  if (Eigen::LLT<Mat<M>>(R).info() != Eigen::Success) {
    return Status::kRejectedBadCovariance;
  }
  return Status::kAccepted;
}

}  // namespace

Stamp secondsToStamp(double seconds) { return static_cast<Stamp>(std::llround(seconds * 1e9)); }
double stampToSeconds(Stamp stamp) { return static_cast<double>(stamp) * 1e-9; }

const char* toString(Status status) {
  switch (status) {
    case Status::kAccepted:
      return "accepted";
    case Status::kInitialized:
      return "initialized";
    case Status::kRejectedOutlier:
      return "rejected: outlier (Mahalanobis gate)";
    case Status::kRejectedNonFinite:
      return "rejected: non-finite value or covariance";
    case Status::kRejectedBadCovariance:
      return "rejected: negative or non positive-definite covariance";
    case Status::kRejectedStale:
      return "rejected: stamp older than the filter time";
    case Status::kRejectedNumerical:
      return "rejected: update would make the state non-finite";
  }
  return "unknown";
}

EkfCore::EkfCore(const EkfConfig& config) : config_(config) { reset(0); }

void EkfCore::reset(Stamp t) {
  StateVector x = StateVector::Zero();
  x.head<3>() = config_.initial_pose;
  StateMatrix P = StateMatrix::Zero();
  P.diagonal().head<3>() = config_.initial_sigma.cwiseAbs2();
  P.diagonal().tail<2>() = config_.initial_twist_sigma.cwiseAbs2();
  store(x, P);
  command_ = Command();
  has_command_ = false;
  stamp_ = t;
  awaiting_first_fix_ = true;
  gps_outliers_in_row_ = 0;
}

Status EkfCore::reset(Stamp t, const mrpt::poses::CPosePDFGaussian& pose,
                      const Eigen::Vector2d& twist) {
  const Eigen::Vector3d mean(pose.mean.x(), pose.mean.y(), pose.mean.phi());
  const Eigen::Matrix3d cov = pose.cov.asEigen();
  if (!mean.allFinite() || !cov.allFinite() || !twist.allFinite()) {
    return Status::kRejectedNonFinite;
  }
  const Eigen::Matrix3d sym = 0.5 * (cov + cov.transpose());
  if ((sym.diagonal().array() < 0.0).any() ||
      Eigen::LLT<Eigen::Matrix3d>(sym + config_.min_variance * Eigen::Matrix3d::Identity())
              .info() != Eigen::Success) {
    return Status::kRejectedBadCovariance;
  }
  StateVector x;
  x << mean, twist;
  StateMatrix P = StateMatrix::Zero();
  P.topLeftCorner<3, 3>() = sym;
  P.diagonal().tail<2>() = config_.initial_twist_sigma.cwiseAbs2();
  conditionCovariance(P);
  store(x, P);
  command_ = Command();
  has_command_ = false;
  stamp_ = t;
  awaiting_first_fix_ = false;
  gps_outliers_in_row_ = 0;
  return Status::kAccepted;
}

StateVector EkfCore::state() const {
  StateVector x;
  x << pose_.mean.x(), pose_.mean.y(), pose_.mean.phi(), twist_;
  return x;
}

StateMatrix EkfCore::covariance() const {
  StateMatrix P;
  P.topLeftCorner<3, 3>() = pose_.cov.asEigen();
  P.topRightCorner<3, 2>() = cross_cov_;
  P.bottomLeftCorner<2, 3>() = cross_cov_.transpose();
  P.bottomRightCorner<2, 2>() = twist_cov_;
  return P;
}

void EkfCore::store(const StateVector& x, const StateMatrix& P) {
  // CPose2D wraps the yaw into (-pi, pi].
  pose_.mean = mrpt::poses::CPose2D(x(kX), x(kY), x(kYaw));
  pose_.cov.asEigen() = P.topLeftCorner<3, 3>();
  cross_cov_ = P.topRightCorner<3, 2>();
  twist_ = x.tail<2>();
  twist_cov_ = P.bottomRightCorner<2, 2>();
}

void EkfCore::conditionCovariance(StateMatrix& P) const {
  P = 0.5 * (P + P.transpose()).eval();
  // Raising diagonal entries only adds a PSD term, so P stays PD.
  P.diagonal() = P.diagonal().cwiseMax(config_.min_variance);
}

void EkfCore::setCommand(const Command& command, Stamp stamp) {
  command_ = command;
  command_stamp_ = stamp;
  has_command_ = true;
}

bool EkfCore::commandActive(Stamp t) const {
  switch (config_.command.use) {
    case CommandUse::kNever:
      return false;
    case CommandUse::kAlways:
      return true;
    case CommandUse::kWhileFresh:
      break;
  }
  return has_command_ && t - command_stamp_ <= secondsToStamp(config_.command.timeout);
}

void EkfCore::propagateCovariance(StateVector& x, StateMatrix& P, double dt,
                                  bool with_command) const {
  MotionInput u;
  u.dt = dt;
  u.command = command_;
  u.blend = with_command ? commandBlend(dt, config_.command.time_constant) : 0.0;

  const StateMatrix F = stateJacobian(x, u);
  const VelocityJacobian G = velocityNoiseJacobian(x, u);
  const ProcessNoise& q = config_.process_noise;
  // Exact discretisation of an Ornstein-Uhlenbeck deviation from the command with
  // stationary variance sigma^2: with time_constant > 0 the result does not depend on
  // how an interval is split into predictions.
  const double gain = u.blend * (2.0 - u.blend);
  const Eigen::Vector2d cmd_var(gain * config_.command.v_sigma * config_.command.v_sigma,
                                gain * config_.command.omega_sigma * config_.command.omega_sigma);
  StateVector q_diag;
  q_diag << q.x, q.y, q.yaw, with_command ? q.v : q.v_without_command,
      with_command ? q.omega : q.omega_without_command;

  x = propagate(x, u);
  P = F * P * F.transpose() + G * cmd_var.asDiagonal() * G.transpose();
  P.diagonal() += dt * q_diag;
  conditionCovariance(P);
}

Status EkfCore::predictTo(Stamp t) {
  if (t < stamp_) {
    return Status::kRejectedStale;
  }
  if (t == stamp_) {
    return Status::kAccepted;
  }
  const bool with_command = commandActive(stamp_);
  if (with_command && config_.command.use == CommandUse::kWhileFresh) {
    // A command that goes stale within the interval drives the motion only until then.
    const Stamp expiry = command_stamp_ + secondsToStamp(config_.command.timeout);
    if (expiry > stamp_ && expiry < t) {
      if (Status s = predictSegment(expiry, true); s != Status::kAccepted) {
        return s;
      }
      return predictSegment(t, false);
    }
  }
  return predictSegment(t, with_command);
}

Status EkfCore::predictSegment(Stamp t, bool with_command) {
  StateVector x = state();
  StateMatrix P = covariance();
  propagateCovariance(x, P, stampToSeconds(t - stamp_), with_command);
  if (!x.allFinite() || !P.allFinite()) {
    // Neither the state nor the time moves: a later predict covers the whole interval.
    return Status::kRejectedNumerical;
  }
  store(x, P);
  stamp_ = t;
  return Status::kAccepted;
}

template <int M>
Status EkfCore::correct(const Vec<M>& innovation, const Eigen::Matrix<double, M, kStateDim>& H,
                        const Mat<M>& R, double gate) {
  const StateVector x = state();
  const StateMatrix P = covariance();
  const Eigen::Matrix<double, kStateDim, M> PHt = P * H.transpose();
  const Mat<M> S = H * PHt + R;
  const Eigen::LLT<Mat<M>> llt(S);
  if (llt.info() != Eigen::Success) {
    return Status::kRejectedNumerical;
  }
  const double d2 = innovation.dot(llt.solve(innovation));
  if (!std::isfinite(d2)) {
    return Status::kRejectedNumerical;
  }
  if (d2 > gate) {
    return Status::kRejectedOutlier;
  }
  const Eigen::Matrix<double, kStateDim, M> K = llt.solve(PHt.transpose()).transpose();
  const StateMatrix IKH = StateMatrix::Identity() - K * H;
  const StateVector x_new = x + K * innovation;
  // Joseph form: stays symmetric PSD even with a suboptimal gain or round-off.
  StateMatrix P_new = IKH * P * IKH.transpose() + K * R * K.transpose();
  conditionCovariance(P_new);
  if (!x_new.allFinite() || !P_new.allFinite()) {
    return Status::kRejectedNumerical;
  }
  store(x_new, P_new);
  return Status::kAccepted;
}

Status EkfCore::initializeFromFix(const GpsMeasurement& m, const Eigen::Matrix2d& R) {
  if (Status s = predictTo(m.stamp); s != Status::kAccepted) {
    return s;
  }
  StateVector x = state();
  StateMatrix P = covariance();
  if (m.antenna.isZero()) {
    x.head<2>() = m.position;
    // The fix replaces what the prior said about x, y, so their correlations go too.
    P.topRows<2>().setZero();
    P.leftCols<2>().setZero();
    P.topLeftCorner<2, 2>() = R;
  } else {
    // base = fix - R(yaw) antenna: the yaw's uncertainty moves the base around the fix.
    const double c = std::cos(x(kYaw)), s = std::sin(x(kYaw));
    const Eigen::Vector2d a = m.antenna;
    const Eigen::Vector2d J(-s * a.x() - c * a.y(), c * a.x() - s * a.y());
    x.head<2>() = m.position - Eigen::Vector2d(c * a.x() - s * a.y(), s * a.x() + c * a.y());
    const Eigen::Matrix<double, 2, kStateDim> cross = -J * P.row(kYaw);
    P.topRows<2>() = cross;
    P.leftCols<2>() = cross.transpose();
    P.topLeftCorner<2, 2>() = R + J * P(kYaw, kYaw) * J.transpose();
  }
  conditionCovariance(P);
  store(x, P);
  awaiting_first_fix_ = false;
  return Status::kInitialized;
}

Status EkfCore::update(const GpsMeasurement& m) {
  Mat<2> R;
  if (Status s = checkMeasurement<2>(m.position, m.covariance, config_.min_variance, R);
      s != Status::kAccepted) {
    return s;
  }
  if (m.stamp < stamp_) {
    return Status::kRejectedStale;
  }
  if (awaiting_first_fix_) {
    return initializeFromFix(m, R);
  }
  if (Status s = predictTo(m.stamp); s != Status::kAccepted) {
    return s;
  }
  Eigen::Matrix<double, 2, kStateDim> H = Eigen::Matrix<double, 2, kStateDim>::Zero();
  H(0, kX) = 1.0;
  H(1, kY) = 1.0;
  Eigen::Vector2d predicted(pose_.mean.x(), pose_.mean.y());
  if (!m.antenna.isZero()) {
    // h(x) = (x, y) + R(yaw) antenna.
    const double c = std::cos(pose_.mean.phi()), s = std::sin(pose_.mean.phi());
    const Eigen::Vector2d a = m.antenna;
    predicted += Eigen::Vector2d(c * a.x() - s * a.y(), s * a.x() + c * a.y());
    H(0, kYaw) = -s * a.x() - c * a.y();
    H(1, kYaw) = c * a.x() - s * a.y();
  }
  const Vec<2> nu = m.position - predicted;
  const Status s = correct<2>(nu, H, R, config_.gps_gate);
  gps_outliers_in_row_ = s == Status::kRejectedOutlier ? gps_outliers_in_row_ + 1 : 0;
  if (config_.gps_reinit_after > 0 && gps_outliers_in_row_ >= config_.gps_reinit_after) {
    gps_outliers_in_row_ = 0;
    return initializeFromFix(m, R);
  }
  return s;
}

Status EkfCore::update(const ImuMeasurement& m) {
  if (!m.has_yaw && !m.has_yaw_rate) {
    return Status::kRejectedBadCovariance;  // nothing selected: a configuration error
  }
  Mat<2> R = Mat<2>::Zero();
  Mat<1> R1;
  if (m.has_yaw_rate) {
    if (Status s = checkMeasurement<1>(Vec<1>(m.yaw_rate), Mat<1>(m.yaw_rate_variance),
                                       config_.min_variance, R1);
        s != Status::kAccepted) {
      return s;
    }
    R(1, 1) = R1(0, 0);
  }
  if (m.has_yaw) {
    Mat<1> R0;
    if (Status s =
            checkMeasurement<1>(Vec<1>(m.yaw), Mat<1>(m.yaw_variance), config_.min_variance, R0);
        s != Status::kAccepted) {
      return s;
    }
    R(0, 0) = R0(0, 0);
  }
  if (m.stamp < stamp_) {
    return Status::kRejectedStale;
  }
  if (Status s = predictTo(m.stamp); s != Status::kAccepted) {
    return s;
  }
  const double nu_rate = m.yaw_rate - twist_(1);
  const double nu_yaw = m.has_yaw ? mrpt::math::wrapToPi(m.yaw - pose_.mean.phi()) : 0.0;
  if (!m.has_yaw || !m.has_yaw_rate) {
    Eigen::Matrix<double, 1, kStateDim> H = Eigen::Matrix<double, 1, kStateDim>::Zero();
    H(0, m.has_yaw ? kYaw : kOmega) = 1.0;
    return correct<1>(Vec<1>(m.has_yaw ? nu_yaw : nu_rate), H,
                      Mat<1>(m.has_yaw ? R(0, 0) : R(1, 1)), config_.imu_rate_gate);
  }
  Eigen::Matrix<double, 2, kStateDim> H = Eigen::Matrix<double, 2, kStateDim>::Zero();
  H(0, kYaw) = 1.0;
  H(1, kOmega) = 1.0;
  return correct<2>(Vec<2>(nu_yaw, nu_rate), H, R, config_.imu_gate);
}

Status EkfCore::update(const OdomTwistMeasurement& m) {
  Mat<2> R;
  if (Status s = checkMeasurement<2>(m.twist, m.covariance, config_.min_variance, R);
      s != Status::kAccepted) {
    return s;
  }
  if (m.stamp < stamp_) {
    return Status::kRejectedStale;
  }
  if (Status s = predictTo(m.stamp); s != Status::kAccepted) {
    return s;
  }
  if (!m.use_v && !m.use_omega) {
    return Status::kRejectedBadCovariance;  // nothing selected: a configuration error
  }
  if (!m.use_v || !m.use_omega) {
    const int i = m.use_v ? 0 : 1;
    Eigen::Matrix<double, 1, kStateDim> H = Eigen::Matrix<double, 1, kStateDim>::Zero();
    H(0, kV + i) = 1.0;
    return correct<1>(Vec<1>(m.twist(i) - twist_(i)), H, Mat<1>(R(i, i)), config_.odom_gate_1dof);
  }
  Eigen::Matrix<double, 2, kStateDim> H = Eigen::Matrix<double, 2, kStateDim>::Zero();
  H(0, kV) = 1.0;
  H(1, kOmega) = 1.0;
  return correct<2>(m.twist - twist_, H, R, config_.odom_gate);
}

std::vector<PredictedEstimate> EkfCore::predictAhead(int steps, double period) const {
  std::vector<PredictedEstimate> out;
  out.reserve(steps > 0 ? static_cast<size_t>(steps) : 0U);
  StateVector x = state();
  StateMatrix P = covariance();
  // The command active now is held over the whole horizon (docs/architecture.md).
  const bool with_command = commandActive(stamp_);
  for (int i = 1; i <= steps; ++i) {
    propagateCovariance(x, P, period, with_command);
    PredictedEstimate e;
    e.horizon = i;
    e.stamp = stamp_ + secondsToStamp(i * period);
    e.x = x;
    e.P = P;
    out.push_back(e);
  }
  return out;
}

}  // namespace ekf_dqn_estimation
