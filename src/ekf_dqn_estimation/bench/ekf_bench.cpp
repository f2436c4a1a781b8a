// Micro-benchmark of the core: one tick's predict + update, and the p-step prediction.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "ekf_dqn_estimation/ekf_core.h"

namespace ekf = ekf_dqn_estimation;

namespace {

template <class F>
double medianMicros(int repetitions, F&& body) {
  std::vector<double> samples;
  samples.reserve(repetitions);
  for (int i = 0; i < repetitions; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    body(i);
    const auto t1 = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  std::nth_element(samples.begin(), samples.begin() + repetitions / 2, samples.end());
  return samples[repetitions / 2];
}

}  // namespace

int main() {
  const int reps = 20000;
  const ekf::Stamp tick = ekf::secondsToStamp(0.1);
  ekf::EkfCore f;
  mrpt::poses::CPosePDFGaussian start;
  start.cov.setDiagonal(std::vector<double>{0.01, 0.01, 0.001});
  f.reset(0, start);
  f.setCommand({0.4, 0.2});

  volatile double sink = 0.0;
  const double predict_update = medianMicros(reps, [&](int i) {
    ekf::OdomTwistMeasurement m;
    m.stamp = (i + 1) * tick;
    m.twist << 0.4, 0.2;
    m.covariance = 1e-4 * Eigen::Matrix2d::Identity();
    f.update(m);  // predicts to the stamp, then corrects
    sink = sink + f.state()(0);
  });
  const double gps_update = medianMicros(reps, [&](int i) {
    ekf::GpsMeasurement g;
    g.stamp = (reps + i + 1) * tick;
    g.position << f.state()(0), f.state()(1);
    g.covariance = 0.0625 * Eigen::Matrix2d::Identity();
    f.update(g);
    sink = sink + f.state()(1);
  });
  const double p2 = medianMicros(reps, [&](int) {
    const auto ahead = f.predictAhead(2, 0.1);
    sink = sink + ahead.back().x(0);
  });

  std::printf("%-36s %10s %10s\n", "ekf_core operation", "median us", "target us");
  std::printf("%-36s %10.3f %10s\n", "predict + odometry update", predict_update, "10");
  std::printf("%-36s %10.3f %10s\n", "predict + GPS update", gps_update, "10");
  std::printf("%-36s %10.3f %10s\n", "p-step prediction, P = 2", p2, "5");
  const bool ok = predict_update <= 10.0 && gps_update <= 10.0 && p2 <= 5.0;
  std::printf("%s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
