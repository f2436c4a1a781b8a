#include <cmath>

#include <gtest/gtest.h>

#include "ekf_dqn_estimation/motion_model.h"

using ekf_dqn_estimation::Command;
using ekf_dqn_estimation::kStateDim;
using ekf_dqn_estimation::kYaw;
using ekf_dqn_estimation::MotionInput;
using ekf_dqn_estimation::StateMatrix;
using ekf_dqn_estimation::StateVector;
using ekf_dqn_estimation::VelocityJacobian;

namespace {

StateVector difference(const StateVector& a, const StateVector& b) {
  StateVector d = a - b;
  d(kYaw) = std::remainder(d(kYaw), 2.0 * M_PI);
  return d;
}

StateMatrix numericStateJacobian(const StateVector& x, const MotionInput& u) {
  const double h = 1e-6;
  StateMatrix J;
  for (int i = 0; i < kStateDim; ++i) {
    StateVector xp = x, xm = x;
    xp(i) += h;
    xm(i) -= h;
    J.col(i) = difference(propagate(xp, u), propagate(xm, u)) / (2 * h);
  }
  return J;
}

VelocityJacobian numericVelocityJacobian(const StateVector& x, MotionInput u) {
  // With blend = 1 the velocities used are the command itself.
  u.blend = 1.0;
  const double h = 1e-6;
  VelocityJacobian J;
  for (int i = 0; i < 2; ++i) {
    MotionInput up = u, um = u;
    (i == 0 ? up.command.v : up.command.omega) += h;
    (i == 0 ? um.command.v : um.command.omega) -= h;
    J.col(i) = difference(propagate(x, up), propagate(x, um)) / (2 * h);
  }
  return J;
}

struct Case {
  double yaw, v, omega, blend, dt;
};

}  // namespace

TEST(MotionModel, JacobiansMatchFiniteDifferences) {
  const Case cases[] = {{0.3, 0.5, 0.4, 0.0, 0.1},     {-2.9, 0.7, 0.0, 0.0, 0.1},
                        {3.1, 0.2, 1e-9, 1.0, 0.1},    {1.0, -0.4, 2.5, 0.5, 0.3},
                        {-1.2, 0.0, -0.8, 0.25, 0.05}, {0.0, 0.3, 1e-5, 0.0, 0.1}};
  for (const Case& c : cases) {
    StateVector x;
    x << 1.5, -2.0, c.yaw, c.v, c.omega;
    MotionInput u;
    u.dt = c.dt;
    u.blend = c.blend;
    u.command = Command{0.35, -0.6};
    EXPECT_LT((stateJacobian(x, u) - numericStateJacobian(x, u)).cwiseAbs().maxCoeff(), 1e-7)
        << "yaw " << c.yaw << " v " << c.v << " omega " << c.omega << " blend " << c.blend;
    MotionInput uc = u;
    uc.command = Command{c.v, c.omega};
    EXPECT_LT((velocityNoiseJacobian(x, uc) - numericVelocityJacobian(x, uc)).cwiseAbs().maxCoeff(),
              1e-7);
  }
}

TEST(MotionModel, StraightLineWhenOmegaIsZero) {
  StateVector x;
  x << 1.0, 2.0, M_PI / 4, 0.5, 0.0;
  MotionInput u;
  u.dt = 2.0;
  const StateVector y = propagate(x, u);
  EXPECT_NEAR(y(0), 1.0 + std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(y(1), 2.0 + std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(y(2), M_PI / 4, 1e-15);
  // Continuous through omega -> 0.
  x(4) = 1e-10;
  EXPECT_LT((propagate(x, u) - y).head<2>().norm(), 1e-9);
}

TEST(MotionModel, ArcMatchesClosedForm) {
  StateVector x;
  x << 0.0, 0.0, 0.2, 0.4, 0.7;
  MotionInput u;
  u.dt = 0.5;
  const StateVector y = propagate(x, u);
  const double r = 0.4 / 0.7;
  EXPECT_NEAR(y(0), r * (std::sin(0.2 + 0.35) - std::sin(0.2)), 1e-12);
  EXPECT_NEAR(y(1), r * (std::cos(0.2) - std::cos(0.2 + 0.35)), 1e-12);
  EXPECT_NEAR(y(2), 0.55, 1e-12);
}

TEST(MotionModel, FullCircleReturnsToStartWithWrappedYaw) {
  StateVector x;
  x << 3.0, -1.0, 0.0, 0.5, 0.5;
  MotionInput u;
  u.dt = 0.01;
  for (int i = 0; i < 1257; ++i) {  // 4 pi / 0.5 / 0.01 ~ one turn at 0.5 rad/s
    x = propagate(x, u);
    ASSERT_LE(std::abs(x(2)), M_PI + 1e-12);
  }
  EXPECT_NEAR(x(0), 3.0, 0.01);
  EXPECT_NEAR(x(1), -1.0, 0.01);
}

TEST(MotionModel, CommandBlendFollowsFirstOrderLag) {
  EXPECT_DOUBLE_EQ(ekf_dqn_estimation::commandBlend(0.1, 0.0), 1.0);
  EXPECT_NEAR(ekf_dqn_estimation::commandBlend(0.1, 0.1), 1.0 - std::exp(-1.0), 1e-15);
  StateVector x = StateVector::Zero();
  MotionInput u;
  u.dt = 0.1;
  u.blend = 1.0;
  u.command = Command{0.3, 0.2};
  const StateVector y = propagate(x, u);
  EXPECT_DOUBLE_EQ(y(3), 0.3);
  EXPECT_DOUBLE_EQ(y(4), 0.2);
}
