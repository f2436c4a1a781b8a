#include "ekf_dqn_safety/sonar_points.h"

#include <cmath>
#include <cstring>

namespace ekf_dqn_safety {

std::vector<PersonPoint> sonarPoints(const CloudView& m, double range, std::string* problem) {
  problem->clear();
  std::vector<PersonPoint> out;
  int ox = -1, oy = -1, orange = -1;
  for (const auto& f : m.fields) {
    if (!f.float32) continue;
    if (f.name == "x") ox = static_cast<int>(f.offset);
    if (f.name == "y") oy = static_cast<int>(f.offset);
    if (f.name == "range") orange = static_cast<int>(f.offset);
  }
  const auto inside = [&](int offset) {
    return offset >= 0 && static_cast<std::size_t>(offset) + 4 <= m.point_step;
  };
  if (!inside(ox) || !inside(oy) || (orange >= 0 && !inside(orange))) {
    *problem = "sonar cloud without float32 x and y inside its " + std::to_string(m.point_step) +
               "-byte points";
    return out;
  }
  if (m.big_endian) {
    *problem = "sonar cloud is big-endian";
    return out;
  }
  // Divided, not multiplied: a forged width x height must not overflow past the check.
  if (m.data == nullptr || m.points > m.size / m.point_step) {
    *problem = "sonar cloud holds " + std::to_string(m.size) + " bytes, too few for its " +
               std::to_string(m.points) + " points of " + std::to_string(m.point_step) + " bytes";
    return out;
  }
  for (std::size_t i = 0; i < m.points; ++i) {
    const std::uint8_t* p = m.data + i * m.point_step;
    float x, y, r = 0.0f;
    std::memcpy(&x, p + ox, 4);
    std::memcpy(&y, p + oy, 4);
    if (orange >= 0) std::memcpy(&r, p + orange, 4);
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    if (orange < 0) r = std::hypot(x, y);
    if (!(r < range)) continue;
    PersonPoint q;
    q.x = x;
    q.y = y;
    out.push_back(q);
  }
  return out;
}

}  // namespace ekf_dqn_safety
