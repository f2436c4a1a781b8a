#include "ekf_dqn_safety/person_locator.h"

#include <algorithm>
#include <cmath>

namespace ekf_dqn_safety {

CameraGeometry CameraGeometry::fromFov(double hfov_deg, int width, double mount_x, double mount_y) {
  CameraGeometry g;
  g.fx = (width / 2.0) / std::tan(hfov_deg * M_PI / 180.0 / 2.0);
  g.cx = (width - 1) / 2.0;
  g.mount_x = mount_x;
  g.mount_y = mount_y;
  g.width = width;
  return g;
}

CameraGeometry CameraGeometry::scaledTo(int new_width) const {
  if (width <= 0 || new_width == width) return *this;
  const double k = static_cast<double>(new_width) / width;
  CameraGeometry g = *this;
  g.fx = fx * k;
  g.cx = (cx + 0.5) * k - 0.5;
  g.width = new_width;
  return g;
}

PersonPoint CameraGeometry::toBase(double u, double z) const {
  // Optical x points right, so a column right of the centre lies at negative base_link y.
  PersonPoint p;
  p.x = mount_x + z;
  p.y = mount_y - (u - cx) / fx * z;
  return p;
}

float PersonLocator::frameScore(const std::vector<PersonPoint>& found) const {
  float best = 0.0f;
  for (const auto& p : found) best = std::max(best, static_cast<float>(p.confidence));
  return best;
}

double CameraGeometry::bearing(double u) const { return std::atan2(-(u - cx), fx); }

}  // namespace ekf_dqn_safety
