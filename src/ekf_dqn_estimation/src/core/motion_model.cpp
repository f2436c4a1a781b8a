#include "ekf_dqn_estimation/motion_model.h"

#include <cmath>

#include <mrpt/poses/CPose2D.h>

namespace ekf_dqn_estimation {

namespace {
// Below this |a| the closed forms lose digits to cancellation; the Taylor series
// are exact to double precision there.
constexpr double kSeriesThreshold = 1e-4;

struct Velocities {
  double v;
  double omega;
};

Velocities velocitiesUsed(const StateVector& x, const MotionInput& u) {
  return {x(kV) + u.blend * (u.command.v - x(kV)),
          x(kOmega) + u.blend * (u.command.omega - x(kOmega))};
}
}  // namespace

double sinc(double a) {
  if (std::abs(a) < kSeriesThreshold) {
    const double a2 = a * a;
    return 1.0 - a2 / 6.0 + a2 * a2 / 120.0;
  }
  return std::sin(a) / a;
}

double sincDerivative(double a) {
  if (std::abs(a) < kSeriesThreshold) {
    return -a / 3.0 + a * a * a / 30.0;
  }
  return (a * std::cos(a) - std::sin(a)) / (a * a);
}

double commandBlend(double dt, double time_constant) {
  if (time_constant <= 0.0) {
    return 1.0;
  }
  return -std::expm1(-dt / time_constant);
}

Eigen::Vector3d unicycleIncrement(double v, double omega, double dt) {
  // Chord of the arc: length v dt sinc(theta/2), heading theta/2.
  const double theta = omega * dt;
  const double chord = v * dt * sinc(0.5 * theta);
  return {chord * std::cos(0.5 * theta), chord * std::sin(0.5 * theta), theta};
}

StateVector propagate(const StateVector& x, const MotionInput& u) {
  const Velocities w = velocitiesUsed(x, u);
  const Eigen::Vector3d d = unicycleIncrement(w.v, w.omega, u.dt);
  const mrpt::poses::CPose2D pose =
      mrpt::poses::CPose2D(x(kX), x(kY), x(kYaw)) + mrpt::poses::CPose2D(d.x(), d.y(), d.z());
  StateVector out;
  out << pose.x(), pose.y(), pose.phi(), w.v, w.omega;
  return out;
}

VelocityJacobian velocityNoiseJacobian(const StateVector& x, const MotionInput& u) {
  const Velocities w = velocitiesUsed(x, u);
  const double dt = u.dt;
  const double half = 0.5 * w.omega * dt;
  const double s = w.v * dt;
  const double k = sinc(half);
  const double dk = sincDerivative(half);
  const double g = x(kYaw) + half;
  const double cg = std::cos(g);
  const double sg = std::sin(g);

  VelocityJacobian G = VelocityJacobian::Zero();
  G(kX, 0) = dt * k * cg;
  G(kY, 0) = dt * k * sg;
  G(kX, 1) = dt * s * 0.5 * (dk * cg - k * sg);
  G(kY, 1) = dt * s * 0.5 * (dk * sg + k * cg);
  G(kYaw, 1) = dt;
  G(kV, 0) = 1.0;
  G(kOmega, 1) = 1.0;
  return G;
}

StateMatrix stateJacobian(const StateVector& x, const MotionInput& u) {
  const Velocities w = velocitiesUsed(x, u);
  const double half = 0.5 * w.omega * u.dt;
  const double arc = w.v * u.dt * sinc(half);
  const double g = x(kYaw) + half;

  StateMatrix F = StateMatrix::Identity();
  F(kX, kYaw) = -arc * std::sin(g);
  F(kY, kYaw) = arc * std::cos(g);
  // The velocities enter only through v', omega' = (1 - blend) (v, omega) + blend u.
  F.block<kStateDim, 2>(0, kV) = (1.0 - u.blend) * velocityNoiseJacobian(x, u);
  return F;
}

}  // namespace ekf_dqn_estimation
