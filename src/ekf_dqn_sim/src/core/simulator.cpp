#include "ekf_dqn_sim/simulator.h"

#include <cmath>
#include <sstream>

#include "ekf_dqn_sim/geometry.h"
#include "ekf_dqn_sim/people.h"

namespace ekf_dqn_sim {
namespace {

// Validates before any member is built from the config.
const SimConfig& checked(const SimConfig& c) {
  validate(c);
  return c;
}

}  // namespace

Simulator::Simulator(WorldConfig world, SimConfig config)
    : world_(std::move(world)),
      cfg_(checked(config)),
      crowd_(world_, cfg_.people_yield),
      physics_(world_, cfg_.robot),
      mission_(world_.targets, cfg_.max_steps),
      caster_(world_, cfg_.camera),
      gps_(cfg_.gps),
      imu_(cfg_.imu),
      odom_(cfg_.odom, cfg_.robot),
      sonar_(cfg_.sonar),
      gps_every_(periodTicks(cfg_.gps.rate_hz, cfg_.control_period)),
      imu_every_(periodTicks(cfg_.imu.rate_hz, cfg_.control_period)),
      odom_every_(periodTicks(cfg_.odom.rate_hz, cfg_.control_period)),
      sonar_every_(periodTicks(cfg_.sonar.rate_hz, cfg_.control_period)),
      camera_every_(periodTicks(cfg_.camera.rate_hz, cfg_.control_period)) {
  reset(0);
}

std::vector<Vec2> Simulator::peopleAt(double t) const {
  std::vector<Vec2> out = Crowd::initialPositions(world_.people);
  for (size_t i = 0; i < out.size(); ++i)
    if (world_.people[i].mode != PathMode::kSocial) out[i] = personPosition(world_.people[i], t);
  return out;
}

BoxSpec Simulator::robotFootprint(const Pose2D& p) const {
  BoxSpec body;
  body.name = "robot";
  body.center = {p.x, p.y};
  body.size_x = cfg_.robot.length;
  body.size_y = cfg_.robot.width;
  body.yaw = p.theta;
  return body;
}

double Simulator::nearestPerson(const Pose2D& robot, size_t* index) const {
  const BoxSpec body = robotFootprint(robot);
  const auto& at = crowd_.positions();
  double best = -1.0;
  for (size_t i = 0; i < at.size(); ++i) {
    const double gap = std::max(0.0, circleBoxDistance(at[i], body) - world_.people[i].radius);
    if (best < 0.0 || gap < best) best = gap, *index = i;
  }
  return best;
}

double Simulator::speedToward(size_t i, const Pose2D& robot, const BodyTwist& twist) const {
  const Vec2 person = crowd_.positions()[i];
  const Vec2 q = closestPointOnBox(person, robotFootprint(robot));
  // Rigid-body velocity of the body point q: v along the heading plus omega x (q - centre).
  const double vx = twist.v * std::cos(robot.theta) - twist.omega * (q.y - robot.y);
  const double vy = twist.v * std::sin(robot.theta) + twist.omega * (q.x - robot.x);
  double nx = person.x - q.x, ny = person.y - q.y;
  double len = std::hypot(nx, ny);
  if (len < 1e-9) nx = person.x - robot.x, ny = person.y - robot.y, len = std::hypot(nx, ny);
  return len < 1e-9 ? 0.0 : (vx * nx + vy * ny) / len;
}

bool Simulator::poseFree(const Pose2D& p, std::string* why) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) {
    *why = "start pose is not finite";
    return false;
  }
  const RobotFootprint fp{cfg_.robot.length, cfg_.robot.width};
  for (const auto& b : world_.boxes) {
    if (robotOverlapsBox(p, fp, b)) {
      *why = "start pose overlaps '" + b.name + "'";
      return false;
    }
  }
  const BoxSpec body = robotFootprint(p);
  const auto people = Crowd::initialPositions(world_.people);
  for (size_t i = 0; i < people.size(); ++i) {
    if (circleBoxDistance(people[i], body) < world_.people[i].radius) {
      *why = "start pose overlaps person '" + world_.people[i].name + "'";
      return false;
    }
  }
  return true;
}

ResetResult Simulator::reset(uint64_t seed, bool randomize_start,
                             const std::optional<Pose2D>& start) {
  ResetResult r;
  Pose2D pose = world_.start.pose;
  if (start) {
    pose = *start;
    if (!poseFree(pose, &r.message)) return r;
  } else if (randomize_start) {
    Rng rng(streamSeed(seed, "start"));
    std::uniform_real_distribution<double> uxy(-world_.start.random_xy, world_.start.random_xy);
    std::uniform_real_distribution<double> uth(-world_.start.random_theta,
                                               world_.start.random_theta);
    bool found = false;
    for (int attempt = 0; attempt < 100 && !found; ++attempt) {
      const Pose2D p{pose.x + uxy(rng), pose.y + uxy(rng), wrapAngle(pose.theta + uth(rng))};
      std::string why;
      if (poseFree(p, &why)) pose = p, found = true;
    }
    if (!found) {
      r.message = "no free randomised start pose in 100 draws around (" + std::to_string(pose.x) +
                  ", " + std::to_string(pose.y) + ") in " + world_.source +
                  " (fields start.random_xy, start.random_theta; check it with "
                  "rosrun ekf_dqn_sim check_world)";
      return r;
    }
  }
  seed_ = seed;
  physics_.placeRobot(pose);
  crowd_.reset(seed);
  physics_.placePeople(crowd_.positions());
  caster_.setPeople(crowd_.positions());
  mission_.reset({pose.x, pose.y});
  size_t nearest = 0;
  if (!world_.people.empty()) mission_.observeSeparation(nearestPerson(pose, &nearest));
  gps_.reset(seed);
  imu_.reset(seed);
  odom_.reset(seed);
  sonar_.reset(seed);
  out_ = TickOutput{};
  out_.truth = pose;
  out_.start_estimate = pose;
  if (cfg_.initialpose_noise) {
    Rng rng(streamSeed(seed, "initialpose"));
    out_.start_estimate.x += gauss(rng, cfg_.start_sigma_xy);
    out_.start_estimate.y += gauss(rng, cfg_.start_sigma_xy);
    out_.start_estimate.theta = wrapAngle(pose.theta + gauss(rng, cfg_.start_sigma_theta));
  }
  measure(BodyTwist{});
  r.ok = true;
  r.start = pose;
  std::ostringstream ss;
  ss << "episode started at (" << pose.x << ", " << pose.y << ", " << pose.theta << ")";
  r.message = ss.str();
  return r;
}

bool Simulator::validCommand(const WheelSpeeds& w, const RobotParams& r, std::string* why) {
  if (!std::isfinite(w.left) || !std::isfinite(w.right)) {
    *why = "wheel speed is NaN or Inf";
    return false;
  }
  // A small tolerance: twist->wheel round trips of limit commands are not exact.
  const double lim = r.max_wheel_speed * (1.0 + 1e-9) + 1e-12;
  if (std::abs(w.left) > lim || std::abs(w.right) > lim) {
    std::ostringstream ss;
    ss << "wheel speed (" << w.left << ", " << w.right << ") beyond +-" << r.max_wheel_speed
       << " rad/s";
    *why = ss.str();
    return false;
  }
  return true;
}

void Simulator::step(const WheelSpeeds& wheels) {
  if (out_.mission.done) return;
  const Pose2D before = out_.truth;
  const BodyTwist previous = out_.truth_twist;
  const BodyTwist twist = wheelsToTwist(wheels, cfg_.robot);
  const double dt = cfg_.control_period / cfg_.substeps;
  const uint32_t tick = mission_.state().tick;
  mission_.beginTick();
  for (int i = 0; i < cfg_.substeps; ++i) {
    const double t = (static_cast<double>(tick) * cfg_.substeps + i + 1) * dt;
    const Pose2D now = physics_.robotPose();
    crowd_.step(
        t, dt,
        {robotFootprint(now), {twist.v * std::cos(now.theta), twist.v * std::sin(now.theta)}});
    physics_.placePeople(crowd_.positions());
    physics_.step(twist, dt);
    const Pose2D p = physics_.robotPose();
    size_t nearest = 0;
    if (!world_.people.empty()) mission_.observeSeparation(nearestPerson(p, &nearest));
    const Contact c = physics_.contact();
    if (c.obstacle) {
      mission_.collide(false, c.name);
      break;
    }
    if (c.person) {
      mission_.observeSeparation(0.0);  // touching, whatever Bullet's contact margin left
      mission_.collidePerson(c.name, speedToward(nearest, p, twist));
      break;
    }
    if (mission_.checkTarget({p.x, p.y})) break;
  }
  const Pose2D after = physics_.robotPose();
  const double tick_end = (tick + 1) * cfg_.control_period;
  crowd_.endTick(tick_end);
  physics_.placePeople(crowd_.positions());
  caster_.setPeople(crowd_.positions());
  mission_.endTick({after.x, after.y});

  out_.truth = after;
  const double dth = wrapAngle(after.theta - before.theta);
  const double mid = before.theta + dth / 2.0;
  out_.truth_twist = {
      ((after.x - before.x) * std::cos(mid) + (after.y - before.y) * std::sin(mid)) /
          cfg_.control_period,
      dth / cfg_.control_period};
  out_.applied = wheels;
  odom_.update(wheels, cfg_.control_period, false);
  measure(previous);
}

void Simulator::measure(const BodyTwist& previous) {
  const MissionState& m = mission_.state();
  out_.mission = m;
  const uint32_t k = m.tick;
  out_.gps = cfg_.gps.enabled && k % gps_every_ == 0 ? gps_.measure(out_.truth) : std::nullopt;
  out_.imu = cfg_.imu.enabled
                 ? imu_.measure(out_.truth_twist, previous, k == 0 ? 0.0 : cfg_.control_period,
                                k % imu_every_ == 0)
                 : std::nullopt;
  out_.odom = std::nullopt;
  if (cfg_.odom.enabled && k % odom_every_ == 0) out_.odom = odom_.state();
  out_.sonar = std::nullopt;
  if (cfg_.sonar.enabled && k % sonar_every_ == 0) {
    out_.sonar = sonar_.measure(out_.truth,
                                [this](double a, double b, double c, double d, double e, double f) {
                                  return caster_.horizontalRange(a, b, c, d, e, f);
                                });
  }
  out_.camera_due = cfg_.camera.enabled && k % camera_every_ == 0;
}

void Simulator::renderCameraExact(RgbdFrame& frame) const { caster_.render(out_.truth, frame); }

bool Simulator::renderCamera(RgbdFrame& frame) const {
  if (!out_.camera_due) return false;
  caster_.render(out_.truth, frame);
  // Seeded per tick so the frame does not depend on which earlier frames were
  // rendered (the camera is off while nobody subscribes).
  Rng rng(streamSeed(seed_, "camera", out_.mission.tick));
  applyDepthNoise(frame, cfg_.camera, rng);
  return true;
}

}  // namespace ekf_dqn_sim
