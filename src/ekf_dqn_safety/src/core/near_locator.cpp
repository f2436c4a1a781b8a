#include "ekf_dqn_safety/near_locator.h"

#include <cmath>
#include <limits>

namespace ekf_dqn_safety {

NearLocator::NearLocator(ModelInfo info, CameraGeometry camera, double threshold,
                         double horizon_row)
    : classifier_(std::move(info)),
      camera_(camera),
      threshold_(threshold),
      horizon_row_(horizon_row) {}

std::vector<PersonPoint> NearLocator::locate(const FrameView& f) {
  last_p_ = classifier_.pNear(makeBlob(f, classifier_.info()));
  if (last_p_ < threshold_) return {};
  double best = std::numeric_limits<double>::infinity();
  int column = -1;
  for (int v = 0; v < f.height && v <= horizon_row_; ++v) {
    const float* row = reinterpret_cast<const float*>(
        reinterpret_cast<const std::uint8_t*>(f.depth) + v * f.depth_step);
    for (int u = 0; u < f.width; ++u)
      if (std::isfinite(row[u]) && row[u] < best) best = row[u], column = u;
  }
  if (column < 0) return {};
  PersonPoint p = camera_.toBase(column, best);
  p.confidence = last_p_;
  return {p};
}

std::string NearLocator::name() const { return "near:" + classifier_.info().onnx_path; }

}  // namespace ekf_dqn_safety
