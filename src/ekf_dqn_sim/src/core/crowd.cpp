#include "ekf_dqn_sim/crowd.h"

#include <algorithm>
#include <cmath>

#include "ekf_dqn_sim/geometry.h"
#include "ekf_dqn_sim/people.h"

namespace ekf_dqn_sim {
namespace {

// (x, y) / n where n = |(x, y)| is known already; zero for a null vector.
Vec2 scaled(double x, double y, double n) { return n > 1e-9 ? Vec2{x / n, y / n} : Vec2{}; }

Vec2 unit(double x, double y) { return scaled(x, y, std::hypot(x, y)); }

}  // namespace

Crowd::Crowd(const WorldConfig& world, bool people_yield, SocialForceParams params)
    : people_(world.people),
      boxes_(world.boxes),
      shapes_(boxShapes(world.boxes)),
      people_yield_(people_yield),
      params_(params) {
  for (size_t i = 0; i < people_.size(); ++i)
    if (people_[i].mode == PathMode::kSocial) social_.push_back(i);
  reset(0);
}

std::vector<Vec2> Crowd::initialPositions(const std::vector<PersonSpec>& people) {
  std::vector<Vec2> out;
  out.reserve(people.size());
  for (const auto& p : people)
    out.push_back(p.mode == PathMode::kSocial ? p.path.front() : personPosition(p, 0.0));
  return out;
}

void Crowd::reset(uint64_t seed) {
  const size_t n = people_.size();
  walked_.assign(n, 0.0);
  positions_ = initialPositions(people_);
  velocities_.assign(n, Vec2{});
  walkers_.resize(n);
  for (size_t i = 0; i < n; ++i) walkers_[i] = {positions_[i], {}, people_[i].radius};
  state_.assign(n, SocialState{});
  for (size_t i : social_) {
    SocialState& s = state_[i];
    s.rng.seed(streamSeed(seed, "people", i));
    s.target = 0;
    advanceWaypoint(i, s);
    s.triggered = people_[i].social.trigger_distance <= 0.0;
    s.waiting = s.triggered ? people_[i].social.wait : 0.0;
  }
}

void Crowd::advanceWaypoint(size_t i, SocialState& s) {
  const size_t n = people_[i].path.size();
  switch (people_[i].social.route) {
    case Route::kLoop:
      s.target = (s.target + 1) % n;
      break;
    case Route::kReverse:
      if ((s.direction > 0 && s.target + 1 == n) || (s.direction < 0 && s.target == 0))
        s.direction = -s.direction;
      s.target = s.direction > 0 ? s.target + 1 : s.target - 1;
      break;
    case Route::kOnce:
      if (s.target + 1 == n) {
        s.finished = true;
      } else {
        ++s.target;
      }
      break;
    case Route::kRandom: {
      std::uniform_int_distribution<size_t> pick(0, n - 2);
      const size_t k = pick(s.rng);
      s.target = k >= s.target ? k + 1 : k;
      break;
    }
  }
}

void Crowd::stepScripted(size_t i, double t, double dt, const BoxSpec& robot) {
  const PersonSpec& p = people_[i];
  if (!people_yield_) {
    walked_[i] = t;  // the closed form, bit for bit
  } else {
    const Vec2 next = personPosition(p, walked_[i] + dt);
    if (circleBoxDistance(next, robot) >= p.radius) walked_[i] += dt;
  }
  const Vec2 now = personPosition(p, walked_[i]);
  velocities_[i] = {(now.x - positions_[i].x) / dt, (now.y - positions_[i].y) / dt};
  positions_[i] = now;
  walkers_[i] = {now, velocities_[i], p.radius};
}

Vec2 Crowd::desiredVelocity(size_t i, SocialState& s, double dt, const RobotBody& robot) {
  const PersonSpec& p = people_[i];
  const Vec2& at = walkers_[i].position;
  if (!s.triggered) {
    const Vec2& c = robot.footprint.center;
    if (std::hypot(c.x - at.x, c.y - at.y) > p.social.trigger_distance) return {};
    s.triggered = true;
    s.waiting = p.social.wait;
  }
  if (s.waiting > 0.0) {
    s.waiting -= dt;
    return {};
  }
  if (s.finished) return {};
  const Vec2& goal = p.path[s.target];
  const double left = std::hypot(goal.x - at.x, goal.y - at.y);
  if (left < params_.arrive_distance) {
    advanceWaypoint(i, s);
    s.waiting = p.social.wait;
    return {};
  }
  // Slowing down into a waypoint where the person will stand, as people do, instead of
  // overshooting it by a relaxation time's worth of walking.
  const bool stops_there =
      p.social.wait > 0.0 || (p.social.route == Route::kOnce && s.target + 1 == p.path.size());
  const double speed = stops_there ? std::min(p.speed, left / (2.0 * params_.relaxation)) : p.speed;
  const Vec2 e = scaled(goal.x - at.x, goal.y - at.y, left);
  return {e.x * speed, e.y * speed};
}

void Crowd::stepSocial(double dt, const RobotBody& robot) {
  std::vector<Vec2> accel(social_.size());
  const RobotShapes seen(robot, params_.robot_lookahead);
  for (size_t k = 0; k < social_.size(); ++k) {
    const size_t i = social_[k];
    const Vec2 desired = desiredVelocity(i, state_[i], dt, robot);
    const Vec2& v = walkers_[i].velocity;
    const double walking = std::hypot(v.x, v.y);
    const Vec2 heading = walking > 0.05 ? scaled(v.x, v.y, walking) : unit(desired.x, desired.y);
    accel[k] = socialAcceleration(i, walkers_, desired, heading, people_[i].social.attention,
                                  shapes_, &seen, params_);
  }
  // Every force above saw the same instant; now everyone moves.
  for (size_t k = 0; k < social_.size(); ++k) {
    const size_t i = social_[k];
    Walker& w = walkers_[i];
    w.velocity = {w.velocity.x + accel[k].x * dt, w.velocity.y + accel[k].y * dt};
    const double speed = std::hypot(w.velocity.x, w.velocity.y);
    const double top = params_.max_speed_factor * people_[i].speed;
    if (speed > top) w.velocity = {w.velocity.x * top / speed, w.velocity.y * top / speed};
    moveOutsideBoxes(w, dt, shapes_);
    positions_[i] = w.position;
    velocities_[i] = w.velocity;
  }
}

void Crowd::step(double t, double dt, const RobotBody& robot) {
  for (size_t i = 0; i < people_.size(); ++i)
    if (people_[i].mode != PathMode::kSocial) stepScripted(i, t, dt, robot.footprint);
  if (!social_.empty()) stepSocial(dt, robot);
}

void Crowd::endTick(double t) {
  for (size_t i = 0; i < people_.size(); ++i) {
    if (people_[i].mode == PathMode::kSocial) continue;
    positions_[i] = personPosition(people_[i], people_yield_ ? walked_[i] : t);
    walkers_[i].position = positions_[i];
  }
}

}  // namespace ekf_dqn_sim
