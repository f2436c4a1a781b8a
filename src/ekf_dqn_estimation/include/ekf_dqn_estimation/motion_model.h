// Unicycle motion model of the differential-drive base, state [x, y, psi, v, omega].
#pragma once

#include <Eigen/Core>

namespace ekf_dqn_estimation {

constexpr int kStateDim = 5;
enum StateIndex { kX = 0, kY = 1, kYaw = 2, kV = 3, kOmega = 4 };

using StateVector = Eigen::Matrix<double, kStateDim, 1>;
using StateMatrix = Eigen::Matrix<double, kStateDim, kStateDim>;
// Columns: d f / d (v', omega'), where v', omega' are the velocities used over the step.
using VelocityJacobian = Eigen::Matrix<double, kStateDim, 2>;

// Body twist command (v, omega) that the base tracks while it is held.
struct Command {
  double v = 0.0;
  double omega = 0.0;
};

// How the state velocities follow a held command over dt. blend = 1 makes the
// velocities jump to the command (ideal wheel controller), 0 ignores the command
// (constant-velocity model); in between is a first-order lag.
struct MotionInput {
  double dt = 0.0;
  Command command;
  double blend = 0.0;
};

// sin(a)/a, exact at 0: the chord factor that keeps the model smooth when omega -> 0.
double sinc(double a);
// d sinc / da.
double sincDerivative(double a);

// Blend factor of a first-order lag with time constant tau over dt (tau <= 0: 1).
double commandBlend(double dt, double time_constant);

// Body-frame displacement (dx, dy, dpsi) of a unicycle that drives at (v, omega) for dt.
Eigen::Vector3d unicycleIncrement(double v, double omega, double dt);

// f(x, u): the velocities first follow the command, then the pose moves along the
// arc they define. The mean pose uses MRPT's SE(2) composition.
StateVector propagate(const StateVector& x, const MotionInput& u);

// F = d f / d x, analytic.
StateMatrix stateJacobian(const StateVector& x, const MotionInput& u);

// G = d f / d (v', omega'): maps velocity noise injected during the step into the state.
VelocityJacobian velocityNoiseJacobian(const StateVector& x, const MotionInput& u);

}  // namespace ekf_dqn_estimation
