#include "ekf_dqn_sim/reachability.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "ekf_dqn_sim/geometry.h"

namespace ekf_dqn_sim {

bool Reachability::reachedAt(const Vec2& p) const {
  const long i = static_cast<long>(std::floor((p.x - x0) / resolution));
  const long j = static_cast<long>(std::floor((p.y - y0) / resolution));
  if (i < 0 || j < 0 || i >= nx || j >= ny) return false;
  return reached[static_cast<std::size_t>(j * nx + i)] != 0;
}

Reachability reachability(const WorldConfig& w, double clearance, double resolution) {
  Reachability out;
  out.resolution = resolution;
  out.target_reachable.assign(w.targets.size(), false);
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x;
  double hi_x = -lo_x, hi_y = -lo_x;
  for (const BoxSpec& b : w.boxes) {
    if (!b.is_wall) continue;
    const double r = 0.5 * std::hypot(b.size_x, b.size_y);
    lo_x = std::min(lo_x, b.center.x - r);
    lo_y = std::min(lo_y, b.center.y - r);
    hi_x = std::max(hi_x, b.center.x + r);
    hi_y = std::max(hi_y, b.center.y + r);
  }
  if (!(lo_x < hi_x)) return out;
  // Two free cells of margin: a fill that gets there has left the walls' hull.
  const double margin = 2.0 * resolution;
  const double x0 = lo_x - margin, y0 = lo_y - margin;
  const auto nx = static_cast<long>(std::ceil((hi_x - lo_x + 2.0 * margin) / resolution));
  const auto ny = static_cast<long>(std::ceil((hi_y - lo_y + 2.0 * margin) / resolution));
  const auto centre = [&](long i, long j) {
    return Vec2{x0 + (static_cast<double>(i) + 0.5) * resolution,
                y0 + (static_cast<double>(j) + 0.5) * resolution};
  };
  out.x0 = x0, out.y0 = y0, out.nx = nx, out.ny = ny;
  std::vector<char> blocked(static_cast<std::size_t>(nx * ny), 0);
  // Each box only marks the cells of its own inflated bounding square.
  for (const BoxSpec& b : w.boxes) {
    const double r = 0.5 * std::hypot(b.size_x, b.size_y) + clearance;
    const long i0 = std::max(0L, static_cast<long>(std::floor((b.center.x - r - x0) / resolution)));
    const long i1 =
        std::min(nx - 1, static_cast<long>(std::ceil((b.center.x + r - x0) / resolution)));
    const long j0 = std::max(0L, static_cast<long>(std::floor((b.center.y - r - y0) / resolution)));
    const long j1 =
        std::min(ny - 1, static_cast<long>(std::ceil((b.center.y + r - y0) / resolution)));
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i)
        if (circleBoxDistance(centre(i, j), b) < clearance) blocked[j * nx + i] = 1;
  }
  const long si = static_cast<long>(std::floor((w.start.pose.x - x0) / resolution));
  const long sj = static_cast<long>(std::floor((w.start.pose.y - y0) / resolution));
  if (si < 0 || sj < 0 || si >= nx || sj >= ny) return out;  // outside the walls' hull
  if (blocked[sj * nx + si]) return out;
  out.start_free = true;
  out.enclosed = true;
  std::vector<char>& seen = out.reached;
  seen.assign(blocked.size(), 0);
  std::deque<long> queue{sj * nx + si};
  seen[sj * nx + si] = 1;
  while (!queue.empty()) {
    const long c = queue.front();
    queue.pop_front();
    ++out.cells_reached;
    const long i = c % nx, j = c / nx;
    if (i == 0 || j == 0 || i == nx - 1 || j == ny - 1) out.enclosed = false;
    const Vec2 p = centre(i, j);
    for (std::size_t t = 0; t < w.targets.size(); ++t) {
      const Vec2& tc = w.targets[t].center;
      if (std::hypot(p.x - tc.x, p.y - tc.y) <= w.targets[t].radius) out.target_reachable[t] = true;
    }
    const long di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const long a = i + di[k], b = j + dj[k];
      if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
      const long n = b * nx + a;
      if (!blocked[n] && !seen[n]) {
        seen[n] = 1;
        queue.push_back(n);
      }
    }
  }
  return out;
}

}  // namespace ekf_dqn_sim
