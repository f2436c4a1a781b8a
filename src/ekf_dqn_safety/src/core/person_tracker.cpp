#include "ekf_dqn_safety/person_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace ekf_dqn_safety {
namespace {

Eigen::Vector2d toGround(const Pose2& pose, const PersonPoint& p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y};
}

std::vector<Eigen::Vector2d> toGround(const Pose2& pose, const std::vector<PersonPoint>& ps) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(ps.size());
  for (const auto& p : ps) out.push_back(toGround(pose, p));
  return out;
}

}  // namespace

Pose2 integrate(const Pose2& p, const Twist2D& cmd, double dt) {
  Pose2 q = p;
  const double dth = cmd.omega * dt;
  if (std::abs(dth) < 1e-9) {
    q.x += cmd.v * dt * std::cos(p.theta);
    q.y += cmd.v * dt * std::sin(p.theta);
  } else {
    const double r = cmd.v / cmd.omega;
    q.x += r * (std::sin(p.theta + dth) - std::sin(p.theta));
    q.y -= r * (std::cos(p.theta + dth) - std::cos(p.theta));
  }
  q.theta = std::remainder(p.theta + dth, 2.0 * M_PI);
  return q;
}

void checkTrackerConfig(const TrackerConfig& c) {
  auto need = [](bool ok, const char* field, const char* range) {
    if (!ok) throw std::invalid_argument(std::string(field) + " must be " + range);
  };
  need(c.gate > 0.0 && c.gate <= 3.0, "track_gate", "in (0, 3] m");
  need(c.timeout > 0.0 && c.timeout <= 10.0, "track_timeout", "in (0, 10] s");
  need(c.accel_sigma > 0.0 && c.accel_sigma <= 20.0, "track_accel_sigma", "in (0, 20] m/s^2");
  need(c.camera_sigma > 0.0 && c.camera_sigma <= 2.0, "camera_sigma", "in (0, 2] m");
  need(c.sonar_sigma > 0.0 && c.sonar_sigma <= 2.0, "sonar_sigma", "in (0, 2] m");
}

PersonTracker::PersonTracker(TrackerConfig c) : cfg_(c) { checkTrackerConfig(c); }

void PersonTracker::reset() {
  tracks_.clear();
  started_ = false;
}

void PersonTracker::predict(double stamp) {
  // The clock went back by more than a track lives (a restarted simulator, a bag played
  // again): nothing tracked belongs to the new time.
  if (started_ && stamp_ - stamp > cfg_.timeout) reset();
  // A detection a little older than the tracks (outside lockstep, frames and scans come
  // at their own times) is carried on to their time (carried()): it never runs back.
  const double dt = started_ ? stamp - stamp_ : 0.0;
  if (!started_ || dt > 0.0) stamp_ = stamp;
  started_ = true;
  if (dt <= 0.0) return;
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = f(1, 3) = dt;
  // White-noise acceleration: what a walker can do to their velocity within dt.
  const double q = cfg_.accel_sigma * cfg_.accel_sigma;
  const double d2 = dt * dt, d3 = d2 * dt / 2.0, d4 = d2 * d2 / 4.0;
  Eigen::Matrix4d qm = Eigen::Matrix4d::Zero();
  qm(0, 0) = qm(1, 1) = d4 * q;
  qm(2, 2) = qm(3, 3) = d2 * q;
  qm(0, 2) = qm(2, 0) = qm(1, 3) = qm(3, 1) = d3 * q;
  for (auto& t : tracks_) {
    t.state = f * t.state;
    t.cov = f * t.cov * f.transpose() + qm;
  }
}

template <typename Eligible>
std::vector<int> PersonTracker::associate(const std::vector<Eigen::Vector2d>& points, double sigma,
                                          Eligible eligible) {
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = 0; j < tracks_.size(); ++j) {
      if (!eligible(tracks_[j], points[i])) continue;
      const double d = (carried(tracks_[j], points[i]) - tracks_[j].state.head<2>()).norm();
      if (d <= cfg_.gate) pairs.emplace_back(d, i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> of_point(points.size(), -1);
  std::vector<bool> used(tracks_.size(), false);
  for (const auto& [d, i, j] : pairs) {
    if (of_point[i] >= 0 || used[j]) continue;
    of_point[i] = static_cast<int>(j);
    used[j] = true;
    correct(tracks_[j], carried(tracks_[j], points[i]), sigma, seen_);
  }
  return of_point;
}

Eigen::Vector2d PersonTracker::carried(const Track& t, const Eigen::Vector2d& z) const {
  // A detection older than the tracks is where the person was: carried on to where they are
  // by their velocity, or a walker would be pulled back along their way.
  return z + lag_ * t.state.tail<2>();
}

void PersonTracker::correct(Track& t, const Eigen::Vector2d& z, double sigma, double stamp) {
  Eigen::Matrix<double, 2, 4> h = Eigen::Matrix<double, 2, 4>::Zero();
  h(0, 0) = h(1, 1) = 1.0;
  const Eigen::Matrix2d s = h * t.cov * h.transpose() + Eigen::Matrix2d::Identity() * sigma * sigma;
  const Eigen::Matrix<double, 4, 2> k = t.cov * h.transpose() * s.inverse();
  t.state += k * (z - h * t.state);
  t.cov = (Eigen::Matrix4d::Identity() - k * h) * t.cov;
  t.last_seen = std::max(t.last_seen, stamp);
  ++t.hits;
}

void PersonTracker::start(const Eigen::Vector2d& z, ObstacleKind kind, double sigma, double stamp) {
  Track t;
  t.id = next_id_++;
  t.kind = kind;
  t.state << z.x(), z.y(), 0.0, 0.0;
  t.cov = Eigen::Matrix4d::Zero();
  t.cov(0, 0) = t.cov(1, 1) = sigma * sigma;
  // Velocity unknown at first: a walker's speed range.
  t.cov(2, 2) = t.cov(3, 3) = 1.0;
  t.last_seen = stamp;
  t.hits = 1;
  tracks_.push_back(t);
}

void PersonTracker::update(double stamp, const Pose2& pose, const std::vector<PersonPoint>& people,
                           const std::vector<PersonPoint>& unlabelled,
                           const std::vector<PersonPoint>& sonar_in_view) {
  // Nothing detected: only the tracks at `stamp` are asked for. A late command asks that
  // too, and is no clock reset.
  const bool nothing = people.empty() && unlabelled.empty() && sonar_in_view.empty();
  if (nothing && started_ && stamp < stamp_) return;
  predict(stamp);
  lag_ = std::max(0.0, stamp_ - stamp);
  seen_ = stamp_ - lag_;
  // The camera says what is a person: it may claim any track, and a claimed sonar track
  // becomes a person.
  const auto cam = toGround(pose, people);
  const auto any = [](const Track&, const Eigen::Vector2d&) { return true; };
  const auto cam_of = associate(cam, cfg_.camera_sigma, any);
  for (size_t i = 0; i < cam.size(); ++i) {
    if (cam_of[i] >= 0) {
      tracks_[static_cast<size_t>(cam_of[i])].kind = ObstacleKind::kPerson;
    } else {
      start(cam[i], ObstacleKind::kPerson, cfg_.camera_sigma, seen_);
    }
  }
  // Sonar returns the camera could label only refine people it labelled, and only from
  // where the person can be: a sonar reports the nearest echo in its cone, so a return
  // farther than the person (beyond the camera point's error) comes from behind them, and
  // would move them out of the way.
  const Eigen::Vector2d robot(pose.x, pose.y);
  associate(toGround(pose, sonar_in_view), cfg_.sonar_sigma,
            [&](const Track& t, const Eigen::Vector2d& z) {
              return t.kind == ObstacleKind::kPerson &&
                     (carried(t, z) - robot).norm() <=
                         (t.state.head<2>() - robot).norm() + cfg_.camera_sigma;
            });
  const auto son = toGround(pose, unlabelled);
  const auto son_of = associate(son, cfg_.sonar_sigma, any);
  for (size_t i = 0; i < son.size(); ++i)
    if (son_of[i] < 0) start(son[i], ObstacleKind::kUnknown, cfg_.sonar_sigma, seen_);
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) { return stamp_ - t.last_seen > cfg_.timeout; }),
                tracks_.end());
}

std::vector<Obstacle> PersonTracker::around(const Pose2& pose) const {
  std::vector<Obstacle> out;
  out.reserve(tracks_.size());
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const auto& t : tracks_) {
    const double dx = t.state(0) - pose.x, dy = t.state(1) - pose.y;
    Obstacle o;
    o.x = c * dx + s * dy;
    o.y = -s * dx + c * dy;
    o.vx = c * t.state(2) + s * t.state(3);
    o.vy = -s * t.state(2) + c * t.state(3);
    o.kind = t.kind;
    o.id = t.id;
    out.push_back(o);
  }
  return out;
}

}  // namespace ekf_dqn_safety
