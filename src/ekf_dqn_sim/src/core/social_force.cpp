#include "ekf_dqn_sim/social_force.h"

#include <algorithm>
#include <cmath>

namespace ekf_dqn_sim {
namespace {

Vec2 operator+(const Vec2& a, const Vec2& b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator-(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.y - b.y}; }
Vec2 operator*(const Vec2& a, double k) { return {a.x * k, a.y * k}; }
double dot(const Vec2& a, const Vec2& b) { return a.x * b.x + a.y * b.y; }
double norm(const Vec2& a) { return std::sqrt(a.x * a.x + a.y * a.y); }

// Where a body of `radius` at p stands to a box: the unit normal pointing away from the box
// and the surface-to-surface distance (negative when they overlap).
struct Gap {
  Vec2 normal;
  double distance;
  Vec2 surface;  // nearest point of the box
};

Gap boxGap(const Vec2& p, double radius, const BoxShape& b) {
  const Vec2 q = b.closest(p);
  const Vec2 d = p - q;
  const double len = norm(d);
  if (len > 1e-9) return {d * (1.0 / len), len - radius, q};
  // Inside: away from the centre (any direction when at the centre).
  const Vec2 c = p - b.center;
  const double lc = norm(c);
  return {lc > 1e-9 ? c * (1.0 / lc) : Vec2{1.0, 0.0}, -radius, q};
}

// Field-of-view weight of something in direction `toward` (unit) for a person looking along
// `heading` (unit, or zero: looking everywhere); `cos_view` is cos(view_half_angle).
double viewWeight(const Vec2& heading, const Vec2& toward, double cos_view,
                  const SocialForceParams& p) {
  if (heading.x == 0.0 && heading.y == 0.0) return 1.0;
  return dot(heading, toward) >= cos_view ? 1.0 : p.behind_weight;
}

// Repulsion of magnitude `magnitude` along `normal` (away from the other), plus, when the
// other is ahead, a sideways share across the walking direction `way` (unit): away from the
// side the other's centre (`centre`, from the person) lies on, to the right when it lies
// straight ahead. The side follows from where the other stands, so it does not flip while
// the person steps aside.
Vec2 repulsion(const Vec2& normal, double magnitude, const Vec2& heading, const Vec2& way,
               const Vec2& centre, const SocialForceParams& p) {
  Vec2 f = normal * magnitude;
  const double ahead = -dot(heading, normal);
  if (ahead <= 0.0 || (way.x == 0.0 && way.y == 0.0)) return f;
  const Vec2 right{way.y, -way.x};
  const double left_of_way = way.x * centre.y - way.y * centre.x;  // > 0: centre on the left
  const double sign = left_of_way >= -0.05 * norm(centre) ? 1.0 : -1.0;
  return f + right * (sign * p.pass_right * magnitude * ahead);
}

// Cheaply true when the box cannot come within `reach` of a body at p.
bool farFrom(const Vec2& p, double reach, const BoxShape& b) {
  const double r = reach + b.bound;
  const Vec2 d = p - b.center;
  return d.x * d.x + d.y * d.y > r * r;
}

}  // namespace

BoxShape::BoxShape(const BoxSpec& b)
    : center(b.center),
      c(std::cos(b.yaw)),
      s(std::sin(b.yaw)),
      hx(b.size_x / 2.0),
      hy(b.size_y / 2.0),
      bound(std::sqrt(hx * hx + hy * hy)) {}

Vec2 BoxShape::closest(const Vec2& p) const {
  const double dx = p.x - center.x, dy = p.y - center.y;
  const double lx = std::clamp(c * dx + s * dy, -hx, hx);
  const double ly = std::clamp(-s * dx + c * dy, -hy, hy);
  return {center.x + c * lx - s * ly, center.y + s * lx + c * ly};
}

RobotShapes::RobotShapes(const RobotBody& robot, double lookahead)
    : now(robot.footprint), later(now) {
  later.center = later.center + robot.velocity * lookahead;
}

std::vector<BoxShape> boxShapes(const std::vector<BoxSpec>& boxes) {
  std::vector<BoxShape> out;
  out.reserve(boxes.size());
  for (const auto& b : boxes) out.emplace_back(b);
  return out;
}

Vec2 socialAcceleration(size_t self, const std::vector<Walker>& walkers,
                        const Vec2& desired_velocity, const Vec2& heading, double attention,
                        const std::vector<BoxShape>& boxes, const RobotShapes* robot,
                        const SocialForceParams& p) {
  const Walker& me = walkers[self];
  Vec2 a = (desired_velocity - me.velocity) * (1.0 / p.relaxation);
  const double want = norm(desired_velocity);
  const Vec2 way = want > 1e-9 ? desired_velocity * (1.0 / want) : heading;
  const double cos_view = std::cos(p.view_half_angle);
  for (const auto& b : boxes) {
    if (farFrom(me.position, me.radius + p.cutoff, b)) continue;
    const Gap g = boxGap(me.position, me.radius, b);
    if (g.distance > p.cutoff) continue;
    a = a +
        repulsion(g.normal,
                  p.obstacle_strength / p.obstacle_range * std::exp(-g.distance / p.obstacle_range),
                  heading, way, b.center - me.position, p);
  }
  for (size_t j = 0; j < walkers.size(); ++j) {
    if (j == self) continue;
    const Vec2 d = me.position - walkers[j].position;
    const double reach = p.person_cutoff + me.radius + walkers[j].radius;
    if (d.x * d.x + d.y * d.y > reach * reach) continue;
    const double len = norm(d);
    const double gap = len - me.radius - walkers[j].radius;
    if (len < 1e-9) continue;
    const Vec2 n = d * (1.0 / len);
    const double mag = p.person_strength / p.person_range * std::exp(-gap / p.person_range) *
                       viewWeight(heading, n * -1.0, cos_view, p);
    a = a + repulsion(n, mag, heading, way, d * -1.0, p);
  }
  if (robot && attention > 0.0) {
    Gap g = boxGap(me.position, me.radius, robot->now);
    const Gap g_later = boxGap(me.position, me.radius, robot->later);
    if (g_later.distance < g.distance) g = g_later;
    if (g.distance <= p.cutoff) {
      const double mag = attention * p.robot_strength / p.robot_range *
                         std::exp(-g.distance / p.robot_range) *
                         viewWeight(heading, g.normal * -1.0, cos_view, p);
      a = a + repulsion(g.normal, mag, heading, way, robot->now.center - me.position, p);
    }
  }
  return a;
}

void moveOutsideBoxes(Walker& w, double dt, const std::vector<BoxShape>& boxes) {
  const Vec2 before = w.position;
  w.position = w.position + w.velocity * dt;
  // Twice: pushed out of one box, a person in a corner may stand in the next.
  bool pushed = true;
  for (int pass = 0; pass < 2 && pushed; ++pass) {
    pushed = false;
    for (const auto& b : boxes) {
      if (farFrom(w.position, w.radius, b)) continue;
      const Gap g = boxGap(w.position, w.radius, b);
      if (g.distance >= 0.0) continue;
      const Vec2 inside = w.position - g.surface;
      if (inside.x * inside.x + inside.y * inside.y < 1e-18) {
        w.position = before;  // the step would end inside the box: stay
        w.velocity = {0.0, 0.0};
        return;
      }
      w.position = g.surface + g.normal * (w.radius + 1e-6);
      pushed = true;
      const double inward = dot(w.velocity, g.normal);
      if (inward < 0.0) w.velocity = w.velocity - g.normal * inward;
    }
  }
}

}  // namespace ekf_dqn_sim
