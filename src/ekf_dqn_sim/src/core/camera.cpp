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
      const double rx = ox - b.cx, ry = oy - b.cy;
      const double lo[2] = {b.c * rx + b.s * ry, -b.s * rx + b.c * ry};
      const double ld[2] = {b.c * dx + b.s * dy, -b.s * dx + b.c * dy};
      const double he[2] = {b.hx, b.hy};
      double s_in = -kInf, s_out = kInf;
      int axis = 0;
      double sign = 1.0;
      bool miss = false;
      for (int a = 0; a < 2 && !miss; ++a) {
        if (std::abs(ld[a]) < 1e-12) {
          miss = std::abs(lo[a]) > he[a];
          continue;
        }
        double t1 = (-he[a] - lo[a]) / ld[a], t2 = (he[a] - lo[a]) / ld[a];
        double sg = -1.0;  // entering through the -axis face
        if (t1 > t2) std::swap(t1, t2), sg = 1.0;
        if (t1 > s_in) s_in = t1, axis = a, sign = sg;
        s_out = std::min(s_out, t2);
      }
      if (miss || s_out < std::max(s_in, 0.0)) continue;
      // Face normal back to the map frame.
      const double lnx = axis == 0 ? sign : 0.0, lny = axis == 1 ? sign : 0.0;
      spans.push_back(
          {s_in, s_out, b.c * lnx - b.s * lny, b.s * lnx + b.c * lny, 0, static_cast<int>(i)});
    }
    const double dd = dx * dx + dy * dy;
    for (size_t i = 0; i < people_.size(); ++i) {
      const Capsule& p = people_[i];
      const double rx = ox - p.x, ry = oy - p.y;
      const double bq = rx * dx + ry * dy, cq = rx * rx + ry * ry - p.r * p.r;
      const double disc = bq * bq - dd * cq;
      if (disc < 0) continue;
      const double sq = std::sqrt(disc);
      const double s_in = (-bq - sq) / dd, s_out = (-bq + sq) / dd;
      if (s_out < 0) continue;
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
