#include "ekf_dqn_sim/people.h"

#include <cmath>
#include <vector>

namespace ekf_dqn_sim {

Vec2 personPosition(const PersonSpec& p, double t) {
  if (p.mode == PathMode::kStatic || p.path.size() < 2 || p.speed <= 0.0) {
    return p.path.empty() ? Vec2{} : p.path.front();
  }
  std::vector<Vec2> pts = p.path;
  if (p.mode == PathMode::kLoop) pts.push_back(p.path.front());
  double total = 0.0;
  for (size_t i = 1; i < pts.size(); ++i)
    total += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
  if (total <= 0.0) return pts.front();
  double s = p.phase + p.speed * t;
  if (p.mode == PathMode::kLoop) {
    s = std::fmod(s, total);
    if (s < 0) s += total;
  } else {
    s = std::fmod(s, 2.0 * total);
    if (s < 0) s += 2.0 * total;
    if (s > total) s = 2.0 * total - s;
  }
  for (size_t i = 1; i < pts.size(); ++i) {
    const double len = std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
    if (s <= len || i + 1 == pts.size()) {
      const double a = len > 0 ? std::min(1.0, s / len) : 0.0;
      return {pts[i - 1].x + a * (pts[i].x - pts[i - 1].x),
              pts[i - 1].y + a * (pts[i].y - pts[i - 1].y)};
    }
    s -= len;
  }
  return pts.back();
}

}  // namespace ekf_dqn_sim
