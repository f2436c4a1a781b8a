// Closed-loop runs on trajectories simulated here with a seeded generator and the noise
// the filter is told about: accuracy (RMSE) and consistency (NEES).
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "ekf_dqn_estimation/ekf_core.h"

namespace ekf = ekf_dqn_estimation;

namespace {

constexpr double kDt = 0.1;
constexpr double kGpsSigma = 0.25;
constexpr double kOdomVSigma = 0.02;
constexpr double kOdomOmegaSigma = 0.02;
constexpr double kGyroSigma = 0.01;
constexpr int kGpsEvery = 2;  // 5 Hz against a 10 Hz tick

struct RunResult {
  double position_rmse = 0.0;
  int updates = 0;
  int rejected = 0;          // a 99.9 % gate rejects ~0.1 % of honest measurements
  std::vector<double> nees;  // per tick
};

void count(RunResult& r, ekf::Status s) {
  ++r.updates;
  r.rejected += ekf::accepted(s) ? 0 : 1;
}

// Independent of the filter's own model code on purpose.
void integrateTruth(ekf::StateVector& s, double v, double w, double dt) {
  const double yaw = s(2);
  if (std::abs(w) > 1e-9) {
    s(0) += v / w * (std::sin(yaw + w * dt) - std::sin(yaw));
    s(1) += v / w * (std::cos(yaw) - std::cos(yaw + w * dt));
  } else {
    s(0) += v * dt * std::cos(yaw);
    s(1) += v * dt * std::sin(yaw);
  }
  s(2) = std::remainder(yaw + w * dt, 2.0 * M_PI);
  s(3) = v;
  s(4) = w;
}

RunResult run(double v_cmd, double w_cmd, int ticks, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  ekf::EkfConfig cfg;
  ekf::EkfCore f(cfg);
  const ekf::ProcessNoise& q = cfg.process_noise;

  const Eigen::Vector3d sigma0(0.2, 0.2, 0.05);
  mrpt::poses::CPosePDFGaussian start;
  start.mean = mrpt::poses::CPose2D(0.0, 0.0, 0.3);
  start.cov.setDiagonal(std::vector<double>{0.04, 0.04, 0.0025});
  f.reset(0, start);
  ekf::StateVector truth;
  truth << sigma0(0) * n01(rng), sigma0(1) * n01(rng), 0.3 + sigma0(2) * n01(rng), 0.0, 0.0;

  RunResult r;
  double sq = 0.0;
  for (int k = 1; k <= ticks; ++k) {
    const ekf::Stamp t = k * ekf::secondsToStamp(kDt);
    // Truth with exactly the noise structure the filter assumes (blend = 1).
    const double v = v_cmd + cfg.command.v_sigma * n01(rng);
    const double w = w_cmd + cfg.command.omega_sigma * n01(rng);
    integrateTruth(truth, v, w, kDt);
    truth(0) += std::sqrt(q.x * kDt) * n01(rng);
    truth(1) += std::sqrt(q.y * kDt) * n01(rng);
    truth(2) += std::sqrt(q.yaw * kDt) * n01(rng);
    truth(3) += std::sqrt(q.v * kDt) * n01(rng);
    truth(4) += std::sqrt(q.omega * kDt) * n01(rng);

    f.setCommand({v_cmd, w_cmd});
    EXPECT_EQ(f.predictTo(t), ekf::Status::kAccepted);
    if (k % kGpsEvery == 0) {
      ekf::GpsMeasurement g;
      g.stamp = t;
      g.position << truth(0) + kGpsSigma * n01(rng), truth(1) + kGpsSigma * n01(rng);
      g.covariance = kGpsSigma * kGpsSigma * Eigen::Matrix2d::Identity();
      count(r, f.update(g));
    }
    ekf::ImuMeasurement imu;
    imu.stamp = t;
    imu.yaw_rate = truth(4) + kGyroSigma * n01(rng);
    imu.yaw_rate_variance = kGyroSigma * kGyroSigma;
    count(r, f.update(imu));
    ekf::OdomTwistMeasurement odom;
    odom.stamp = t;
    odom.twist << truth(3) + kOdomVSigma * n01(rng), truth(4) + kOdomOmegaSigma * n01(rng);
    odom.covariance =
        Eigen::Vector2d(kOdomVSigma * kOdomVSigma, kOdomOmegaSigma * kOdomOmegaSigma).asDiagonal();
    count(r, f.update(odom));

    ekf::StateVector e = truth - f.state();
    e(2) = std::remainder(e(2), 2.0 * M_PI);
    sq += e.head<2>().squaredNorm();
    r.nees.push_back(e.dot(Eigen::LLT<ekf::StateMatrix>(f.covariance()).solve(e)));
  }
  r.position_rmse = std::sqrt(sq / ticks);
  return r;
}

// Wilson-Hilferty: accurate to < 0.1 % for the hundreds of degrees of freedom used here.
double chiSquareQuantile(double z, double dof) {
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

}  // namespace

TEST(Trajectories, StraightLinePositionRmseWellUnderGpsSigma) {
  const RunResult r = run(0.5, 0.0, 600, 11);
  std::printf("straight: position RMSE %.4f m (GPS sigma %.2f m)\n", r.position_rmse, kGpsSigma);
  EXPECT_LT(r.position_rmse, 0.5 * kGpsSigma);
  EXPECT_LE(r.rejected, r.updates / 100);
}

TEST(Trajectories, CirclePositionRmseWellUnderGpsSigma) {
  const RunResult r = run(0.4, 0.5, 600, 12);
  std::printf("circle: position RMSE %.4f m (GPS sigma %.2f m)\n", r.position_rmse, kGpsSigma);
  EXPECT_LT(r.position_rmse, 0.5 * kGpsSigma);
  EXPECT_LE(r.rejected, r.updates / 100);
}

TEST(Trajectories, NeesInsideChiSquareBand) {
  // Monte Carlo NEES (Bar-Shalom): average over M runs per tick, compare with the
  // two-sided 95 % band of chi2(M n) / M.
  const int runs = 40;
  const int ticks = 500;
  const int n = ekf::kStateDim;
  std::vector<double> mean_nees(ticks, 0.0);
  int updates = 0;
  int rejected = 0;
  for (int m = 0; m < runs; ++m) {
    const RunResult r = run(0.4, (m % 2 == 0) ? 0.3 : 0.0, ticks, 100 + m);
    updates += r.updates;
    rejected += r.rejected;
    for (int k = 0; k < ticks; ++k) {
      mean_nees[k] += r.nees[k] / runs;
    }
  }
  const double lo = chiSquareQuantile(-1.959964, runs * n) / runs;
  const double hi = chiSquareQuantile(1.959964, runs * n) / runs;
  int inside = 0;
  double grand = 0.0;
  for (double e : mean_nees) {
    inside += (e >= lo && e <= hi) ? 1 : 0;
    grand += e / ticks;
  }
  const double fraction = static_cast<double>(inside) / ticks;
  std::printf("NEES: mean %.3f (dof %d), band [%.3f, %.3f], %.1f %% of ticks inside\n", grand, n,
              lo, hi, 100.0 * fraction);
  EXPECT_GT(grand, lo);
  EXPECT_LT(grand, hi);
  EXPECT_GT(fraction, 0.90);
  std::printf("gated out %d of %d honest measurements\n", rejected, updates);
  EXPECT_LE(rejected, updates / 200);
}
