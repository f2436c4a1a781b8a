#include "ekf_dqn_sim/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ekf_dqn_sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Fixed light direction in the map plane: gives faces distinct shades.
constexpr double kLightX = 0.6, kLightY = 0.8;
constexpr double kHeadHeight = 0.28;
constexpr Rgb kSkin{224, 172, 140};

Rgb shade(const Rgb& c, double f) {
  return {static_cast<uint8_t>(c[0] * f), static_cast<uint8_t>(c[1] * f),
          static_cast<uint8_t>(c[2] * f)};
}

double sideShade(double nx, double ny) { return 0.6 + 0.4 * std::abs(nx * kLightX + ny * kLightY); }

// A primitive's extent along one column's horizontal ray, in depth units.
struct Span {
  double s_in, s_out;
  double nx, ny;  // map-frame normal of the side face entered
  int kind;       // 0 box, 1 capsule
  int index;
};

// Where the horizontal ray (ox, oy) + s (dx, dy) enters and leaves a yawed box footprint
// (centre cx, cy; cos c, sin s of its yaw; half sizes hx, hy), and the face it enters
// through; false when it misses or the footprint lies behind the origin.
struct Crossing {
  double s_in, s_out;
  int axis;
  double sign;
};

bool crossFootprint(double cx, double cy, double c, double s, double hx, double hy, double ox,
                    double oy, double dx, double dy, Crossing* out) {
  const double rx = ox - cx, ry = oy - cy;
  const double lo[2] = {c * rx + s * ry, -s * rx + c * ry};
  const double ld[2] = {c * dx + s * dy, -s * dx + c * dy};
  const double he[2] = {hx, hy};
  double s_in = -kInf, s_out = kInf;
  int axis = 0;
  double sign = 1.0;
  for (int a = 0; a < 2; ++a) {
    if (std::abs(ld[a]) < 1e-12) {
      if (std::abs(lo[a]) > he[a]) return false;
      continue;
    }
    double t1 = (-he[a] - lo[a]) / ld[a], t2 = (he[a] - lo[a]) / ld[a];
    double sg = -1.0;  // entering through the -axis face
    if (t1 > t2) std::swap(t1, t2), sg = 1.0;
    if (t1 > s_in) s_in = t1, axis = a, sign = sg;
    s_out = std::min(s_out, t2);
  }
  if (s_out < std::max(s_in, 0.0)) return false;
  *out = {s_in, s_out, axis, sign};
  return true;
}

// The same for a circle of radius r at (x, y); dd = dx^2 + dy^2.
bool crossCircle(double x, double y, double r, double ox, double oy, double dx, double dy,
                 double dd, double* s_in, double* s_out) {
  const double rx = ox - x, ry = oy - y;
  const double bq = rx * dx + ry * dy, cq = rx * rx + ry * ry - r * r;
  const double disc = bq * bq - dd * cq;
  if (disc < 0) return false;
  const double sq = std::sqrt(disc);
  *s_in = (-bq - sq) / dd;
  *s_out = (-bq + sq) / dd;
  return *s_out >= 0;
}

}  // namespace

Intrinsics cameraIntrinsics(const CameraConfig& c) {
  Intrinsics k;
  k.fx = (c.width / 2.0) / std::tan(c.hfov_deg * kDeg / 2.0);
  k.fy = (c.height / 2.0) / std::tan(c.vfov_deg * kDeg / 2.0);
  k.cx = (c.width - 1) / 2.0;
  k.cy = (c.height - 1) / 2.0;
  return k;
}

RayCaster::RayCaster(const WorldConfig& w, const CameraConfig& cam)
    : cam_(cam), k_(cameraIntrinsics(cam)), floor_(w.floor_color) {
  for (const auto& b : w.boxes)
    boxes_.push_back({b.center.x, b.center.y, std::cos(b.yaw), std::sin(b.yaw), b.size_x / 2,
                      b.size_y / 2, b.size_z, b.color});
  for (const auto& p : w.people)
    people_.push_back({p.path.front().x, p.path.front().y, p.radius, p.height, p.color});
  for (const auto& t : w.targets) discs_.push_back({t.center.x, t.center.y, t.radius, t.color});
}

void RayCaster::setPeople(const std::vector<Vec2>& positions) {
  for (size_t i = 0; i < people_.size() && i < positions.size(); ++i) {
    people_[i].x = positions[i].x;
    people_[i].y = positions[i].y;
  }
}

void RayCaster::render(const Pose2D& robot, RgbdFrame& out,
                       std::vector<int16_t>* person_mask) const {
  const int W = cam_.width, H = cam_.height;
  out.width = W;
  out.height = H;
  if (person_mask) person_mask->assign(static_cast<size_t>(W) * H, -1);
  out.rgb.assign(static_cast<size_t>(W) * H * 3, 0);
  out.depth.assign(static_cast<size_t>(W) * H, std::numeric_limits<float>::quiet_NaN());
  const double ct = std::cos(robot.theta), st = std::sin(robot.theta);
  const double ox = robot.x + ct * cam_.mount_x - st * cam_.mount_y;
  const double oy = robot.y + st * cam_.mount_x + ct * cam_.mount_y;
  const double oz = cam_.mount_z;

  std::vector<Span> spans;
  spans.reserve(boxes_.size() + people_.size());
  std::vector<double> disc_in(discs_.size()), disc_out(discs_.size());

  for (int u = 0; u < W; ++u) {
    // Optical x is to the right; the horizontal ray moves 1 forward and
    // -(u-cx)/fx to the left per metre of depth.
    const double left = -(u - k_.cx) / k_.fx;
    const double dx = ct - st * left, dy = st + ct * left;
    spans.clear();
    for (size_t i = 0; i < boxes_.size(); ++i) {
      const Box& b = boxes_[i];
      Crossing x;
      if (!crossFootprint(b.cx, b.cy, b.c, b.s, b.hx, b.hy, ox, oy, dx, dy, &x)) continue;
      // Face normal back to the map frame.
      const double lnx = x.axis == 0 ? x.sign : 0.0, lny = x.axis == 1 ? x.sign : 0.0;
      spans.push_back(
          {x.s_in, x.s_out, b.c * lnx - b.s * lny, b.s * lnx + b.c * lny, 0, static_cast<int>(i)});
    }
    const double dd = dx * dx + dy * dy;
    for (size_t i = 0; i < people_.size(); ++i) {
      const Capsule& p = people_[i];
      double s_in, s_out;
      if (!crossCircle(p.x, p.y, p.r, ox, oy, dx, dy, dd, &s_in, &s_out)) continue;
      const double rx = ox - p.x, ry = oy - p.y;
      spans.push_back(
          {s_in, s_out, (rx + s_in * dx) / p.r, (ry + s_in * dy) / p.r, 1, static_cast<int>(i)});
    }
    std::sort(spans.begin(), spans.end(),
              [](const Span& a, const Span& b) { return a.s_in < b.s_in; });
    for (size_t i = 0; i < discs_.size(); ++i) {
      const Disc& d = discs_[i];
      const double rx = ox - d.x, ry = oy - d.y;
      const double bq = rx * dx + ry * dy, cq = rx * rx + ry * ry - d.r * d.r;
      const double disc = bq * bq - dd * cq;
      disc_in[i] = kInf, disc_out[i] = -kInf;
      if (disc >= 0) {
        disc_in[i] = (-bq - std::sqrt(disc)) / dd;
        disc_out[i] = (-bq + std::sqrt(disc)) / dd;
      }
    }

    for (int v = 0; v < H; ++v) {
      const double up = -(v - k_.cy) / k_.fy;  // dz per metre of depth
      double best = kInf;
      int person = -1;
      Rgb color = cam_.background;
      for (const Span& sp : spans) {
        if (sp.s_in >= best) break;
        double s_hit = kInf, f = 1.0;
        if (sp.kind == 0) {
          const Box& b = boxes_[sp.index];
          double z_lo = -kInf, z_hi = kInf;
          if (std::abs(up) < 1e-12) {
            if (oz < 0 || oz > b.hz) continue;
          } else {
            const double a1 = -oz / up, a2 = (b.hz - oz) / up;
            z_lo = std::min(a1, a2), z_hi = std::max(a1, a2);
          }
          const double enter = std::max({sp.s_in, z_lo, 0.0});
          if (enter > std::min(sp.s_out, z_hi)) continue;
          s_hit = enter;
          f = z_lo > sp.s_in ? 1.0 : sideShade(sp.nx, sp.ny);
          if (s_hit < best) best = s_hit, color = shade(b.color, f), person = -1;
        } else {
          const Capsule& p = people_[sp.index];
          const double z_in = oz + sp.s_in * up;
          if (z_in >= p.r && z_in <= p.h - p.r) {
            s_hit = sp.s_in;
            f = sideShade(sp.nx, sp.ny);
          } else {
            // Above or below the cylinder part: only a cap can be hit.
            const double zc = z_in > p.r ? p.h - p.r : p.r;
            const double rx = ox - p.x, ry = oy - p.y, rz = oz - zc;
            const double a = dd + up * up, bq = rx * dx + ry * dy + rz * up,
                         cq = rx * rx + ry * ry + rz * rz - p.r * p.r;
            const double disc = bq * bq - a * cq;
            if (disc < 0) continue;
            s_hit = (-bq - std::sqrt(disc)) / a;
            if (s_hit < 0) continue;
            f = 0.85;
          }
          if (s_hit < best) {
            best = s_hit;
            person = sp.index;
            // A skin-coloured head gives the person detector a shape cue.
            const bool head = oz + s_hit * up > p.h - kHeadHeight;
            color = shade(head ? kSkin : p.color, f);
          }
        }
      }
      if (up < 0) {
        const double s_floor = -oz / up;
        if (s_floor < best) {
          best = s_floor;
          person = -1;
          color = floor_;
          for (size_t i = 0; i < discs_.size(); ++i) {
            if (s_floor >= disc_in[i] && s_floor <= disc_out[i]) {
              color = discs_[i].color;
              break;
            }
          }
        }
      }
      const size_t idx = static_cast<size_t>(v) * W + u;
      if (best < kInf) out.depth[idx] = static_cast<float>(best);
      if (person_mask) (*person_mask)[idx] = static_cast<int16_t>(person);
      out.rgb[idx * 3 + 0] = color[0];
      out.rgb[idx * 3 + 1] = color[1];
      out.rgb[idx * 3 + 2] = color[2];
    }
  }
}

double RayCaster::horizontalRange(double ox, double oy, double z, double dx, double dy,
                                  double max_range) const {
  double best = kInf;
  for (const Box& b : boxes_) {
    if (z < 0.0 || z > b.hz) continue;
    Crossing x;
    if (crossFootprint(b.cx, b.cy, b.c, b.s, b.hx, b.hy, ox, oy, dx, dy, &x))
      best = std::min(best, std::max(x.s_in, 0.0));
  }
  const double dd = dx * dx + dy * dy;
  for (const Capsule& p : people_) {
    if (z < 0.0 || z > p.h) continue;
    // Below the cylinder part (or above it) the ray cuts a cap: a narrower circle.
    const double into_cap = z < p.r ? p.r - z : z > p.h - p.r ? z - (p.h - p.r) : 0.0;
    double s_in, s_out;
    if (crossCircle(p.x, p.y, std::sqrt(p.r * p.r - into_cap * into_cap), ox, oy, dx, dy, dd, &s_in,
                    &s_out))
      best = std::min(best, std::max(s_in, 0.0));
  }
  return best <= max_range ? best : -1.0;
}

void applyDepthNoise(RgbdFrame& frame, const CameraConfig& cam, Rng& rng) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (float& d : frame.depth) {
    const double n = unit(rng);
    const double hole = uni(rng);
    if (!std::isfinite(d) || d < cam.min_depth || d > cam.max_depth ||
        hole < cam.hole_probability) {
      d = nan;
      continue;
    }
    const double z = d;
    const double sigma = cam.depth_noise_scale * (0.0012 + 0.0019 * (z - 0.4) * (z - 0.4));
    d = static_cast<float>(z + sigma * n);
  }
}

}  // namespace ekf_dqn_sim
