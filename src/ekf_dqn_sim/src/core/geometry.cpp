#include "ekf_dqn_sim/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ekf_dqn_sim {

double circleBoxDistance(const Vec2& p, const BoxSpec& b) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double dx = p.x - b.center.x, dy = p.y - b.center.y;
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  const double ex = std::max(0.0, std::abs(lx) - b.size_x / 2.0);
  const double ey = std::max(0.0, std::abs(ly) - b.size_y / 2.0);
  return std::hypot(ex, ey);
}

Vec2 closestPointOnBox(const Vec2& p, const BoxSpec& b) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double dx = p.x - b.center.x, dy = p.y - b.center.y;
  const double lx = std::clamp(c * dx + s * dy, -b.size_x / 2.0, b.size_x / 2.0);
  const double ly = std::clamp(-s * dx + c * dy, -b.size_y / 2.0, b.size_y / 2.0);
  return {b.center.x + c * lx - s * ly, b.center.y + s * lx + c * ly};
}

namespace {
struct Rect {
  Vec2 c;
  double hx, hy, yaw;
};

std::array<Vec2, 4> corners(const Rect& r) {
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  std::array<Vec2, 4> out;
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    const double lx = sx[i] * r.hx, ly = sy[i] * r.hy;
    out[i] = {r.c.x + c * lx - s * ly, r.c.y + s * lx + c * ly};
  }
  return out;
}

bool separated(const std::array<Vec2, 4>& a, const std::array<Vec2, 4>& b, double yaw) {
  for (int axis = 0; axis < 2; ++axis) {
    const double ax = axis == 0 ? std::cos(yaw) : -std::sin(yaw);
    const double ay = axis == 0 ? std::sin(yaw) : std::cos(yaw);
    double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
    for (int i = 0; i < 4; ++i) {
      const double pa = a[i].x * ax + a[i].y * ay, pb = b[i].x * ax + b[i].y * ay;
      amin = std::min(amin, pa), amax = std::max(amax, pa);
      bmin = std::min(bmin, pb), bmax = std::max(bmax, pb);
    }
    if (amax < bmin || bmax < amin) return true;
  }
  return false;
}
}  // namespace

bool robotOverlapsBox(const Pose2D& pose, const RobotFootprint& fp, const BoxSpec& b) {
  const Rect r{{pose.x, pose.y}, fp.length / 2.0, fp.width / 2.0, pose.theta};
  const Rect o{b.center, b.size_x / 2.0, b.size_y / 2.0, b.yaw};
  const auto ca = corners(r), cb = corners(o);
  return !separated(ca, cb, r.yaw) && !separated(ca, cb, o.yaw);
}

}  // namespace ekf_dqn_sim
