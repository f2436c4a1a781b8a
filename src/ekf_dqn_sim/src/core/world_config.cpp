#include "ekf_dqn_sim/world_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "ekf_dqn_sim/crowd.h"
#include "ekf_dqn_sim/geometry.h"
#include "ekf_dqn_sim/reachability.h"

namespace ekf_dqn_sim {
namespace {

// Sane bounds (README "World files"): a value beyond them is a typo, and would make the
// reachability grid (0.05 m cells over the walls) absurdly large.
constexpr double kMaxCoordinate = 100.0;                    // m, |x| and |y| of every point
constexpr double kMaxLength = 100.0;                        // m, box side, target and person radius
constexpr double kMaxHeight = 10.0;                         // m, box and person height
constexpr double kMaxAngle = 2.0 * 3.14159265358979323846;  // rad, |yaw| and |theta|
constexpr double kMaxRandomXy = 10.0;  // m, half-width of the randomised start box
// People per world: about 1,500 ticks/s with this many social people (README, `sim_bench
// --people`); a crowd larger than that is a typo or needs another simulator.
constexpr size_t kMaxPeople = 100;
constexpr double kPi = 3.14159265358979323846;

// Carries the file name and the dotted field path so every error names both.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw WorldFileError(source_ + ": field '" + field + "': " + what);
  }

  void requireMap(const YAML::Node& n, const std::string& field) const {
    if (!n.IsMap()) fail(field, "expected a mapping");
  }

  void checkKeys(const YAML::Node& n, const std::string& field,
                 const std::set<std::string>& allowed) const {
    requireMap(n, field);
    // yaml-cpp keeps both entries of a repeated key and n[key] returns one of them.
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) fail(join(field, key), "unknown key");
      if (!seen.insert(key).second) fail(join(field, key), "duplicate key");
    }
  }

  YAML::Node require(const YAML::Node& n, const std::string& field, const std::string& key) const {
    const YAML::Node child = n[key];
    if (!child) fail(join(field, key), "missing");
    return child;
  }

  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(field, "expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(field, "must be finite");
    return v;
  }

  double number(const YAML::Node& n, const std::string& field, const std::string& key) const {
    return number(require(n, field, key), join(field, key));
  }

  double numberOr(const YAML::Node& n, const std::string& field, const std::string& key,
                  double def) const {
    return n[key] ? number(n[key], join(field, key)) : def;
  }

  double positive(const YAML::Node& n, const std::string& field, const std::string& key) const {
    const double v = number(n, field, key);
    if (v <= 0.0) fail(join(field, key), "must be > 0");
    return v;
  }

  std::string string(const YAML::Node& n, const std::string& field, const std::string& key) const {
    const YAML::Node c = require(n, field, key);
    if (!c.IsScalar()) fail(join(field, key), "expected a string");
    return c.Scalar();
  }

  Vec2 vec2(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence() || n.size() != 2) fail(field, "expected [x, y]");
    return {coordinate(n[0], field + "[0]"), coordinate(n[1], field + "[1]")};
  }

  double coordinate(const YAML::Node& n, const std::string& field) const {
    const double v = number(n, field);
    if (std::abs(v) > kMaxCoordinate)
      fail(field, "must be within +-" + text(kMaxCoordinate) + " m of the map origin");
    return v;
  }

  // A positive size up to `max`.
  void size(double v, const std::string& field, double max) const {
    if (v <= 0.0) fail(field, "must be > 0");
    if (v > max) fail(field, "must be <= " + text(max) + " m");
  }

  static std::string text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  Rgb color(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence() || n.size() != 3) fail(field, "expected [r, g, b] in 0..255");
    Rgb c{};
    for (int i = 0; i < 3; ++i) {
      const double v = number(n[i], field);
      if (v < 0 || v > 255 || v != std::floor(v))
        fail(field, "colour components must be integers in 0..255 (not fractions)");
      c[i] = static_cast<uint8_t>(std::lround(v));
    }
    return c;
  }

  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }
  static std::string index(const std::string& a, size_t i) {
    return a + "[" + std::to_string(i) + "]";
  }

 private:
  std::string source_;
};

BoxSpec readBox(const Reader& r, const YAML::Node& n, const std::string& f, bool is_wall,
                const Rgb& def_color) {
  r.checkKeys(n, f, {"name", "center", "size", "yaw", "color"});
  BoxSpec b;
  b.is_wall = is_wall;
  b.name = r.string(n, f, "name");
  b.center = r.vec2(r.require(n, f, "center"), f + ".center");
  const YAML::Node s = r.require(n, f, "size");
  if (!s.IsSequence() || s.size() != 3) r.fail(f + ".size", "expected [sx, sy, sz]");
  b.size_x = r.number(s[0], f + ".size[0]");
  b.size_y = r.number(s[1], f + ".size[1]");
  b.size_z = r.number(s[2], f + ".size[2]");
  r.size(b.size_x, f + ".size[0]", kMaxLength);
  r.size(b.size_y, f + ".size[1]", kMaxLength);
  r.size(b.size_z, f + ".size[2]", kMaxHeight);
  b.yaw = r.numberOr(n, f, "yaw", 0.0);
  if (std::abs(b.yaw) > kMaxAngle) r.fail(f + ".yaw", "must be within +-2 pi rad");
  b.color = n["color"] ? r.color(n["color"], f + ".color") : def_color;
  return b;
}

// Ranges a real person has (README "World files"): beyond them a value is a typo.
constexpr double kMaxScriptedSpeed = 3.0;                       // m/s, a run
constexpr double kMinSocialSpeed = 0.5, kMaxSocialSpeed = 1.4;  // m/s, walking
constexpr double kMaxWait = 600.0;                              // s at a waypoint
constexpr double kMaxTriggerDistance = 20.0;                    // m

Route readRoute(const Reader& r, const YAML::Node& n, const std::string& f) {
  const std::string route = n["route"] ? r.string(n, f, "route") : "loop";
  if (route == "loop") return Route::kLoop;
  if (route == "reverse") return Route::kReverse;
  if (route == "once") return Route::kOnce;
  if (route == "random") return Route::kRandom;
  r.fail(f + ".route", "expected loop, reverse, once or random, got '" + route + "'");
}

double inRange(const Reader& r, const YAML::Node& n, const std::string& f, const std::string& key,
               double def, double lo, double hi, const std::string& unit) {
  const double v = r.numberOr(n, f, key, def);
  if (v < lo || v > hi)
    r.fail(f + "." + key, "must be in [" + Reader::text(lo) + ", " + Reader::text(hi) + "]" +
                              (unit.empty() ? "" : " " + unit));
  return v;
}

void readSocial(const Reader& r, const YAML::Node& n, const std::string& f, PersonSpec& p) {
  if (!n["speed"]) r.fail(f + ".speed", "missing (the desired walking speed, m/s)");
  p.speed = inRange(r, n, f, "speed", 0.0, kMinSocialSpeed, kMaxSocialSpeed, "m/s");
  if (n["phase"]) r.fail(f + ".phase", "only scripted people have a phase");
  p.social.route = readRoute(r, n, f);
  p.social.wait = inRange(r, n, f, "wait", 0.0, 0.0, kMaxWait, "s");
  p.social.attention = inRange(r, n, f, "attention", 1.0, 0.0, 1.0, "");
  p.social.trigger_distance =
      inRange(r, n, f, "trigger_distance", 0.0, 0.0, kMaxTriggerDistance, "m");
}

PersonSpec readPerson(const Reader& r, const YAML::Node& n, const std::string& f) {
  r.checkKeys(n, f,
              {"name", "radius", "height", "speed", "phase", "mode", "path", "color", "route",
               "wait", "attention", "trigger_distance"});
  PersonSpec p;
  p.name = r.string(n, f, "name");
  p.radius = n["radius"] ? r.positive(n, f, "radius") : p.radius;
  p.height = n["height"] ? r.positive(n, f, "height") : p.height;
  r.size(p.radius, f + ".radius", kMaxLength);
  r.size(p.height, f + ".height", kMaxHeight);
  if (p.height < 2.0 * p.radius) r.fail(f + ".height", "must be >= 2 * radius");
  const std::string mode = n["mode"] ? r.string(n, f, "mode") : "static";
  if (mode == "static") {
    p.mode = PathMode::kStatic;
  } else if (mode == "loop") {
    p.mode = PathMode::kLoop;
  } else if (mode == "reverse") {
    p.mode = PathMode::kReverse;
  } else if (mode == "social") {
    p.mode = PathMode::kSocial;
  } else {
    r.fail(f + ".mode", "expected static, loop, reverse or social, got '" + mode + "'");
  }
  if (p.mode == PathMode::kSocial) {
    readSocial(r, n, f, p);
  } else {
    for (const char* key : {"route", "wait", "attention", "trigger_distance"})
      if (n[key]) r.fail(f + "." + key, "only social people (mode: social) have it");
    p.speed = inRange(r, n, f, "speed", 0.0, 0.0, kMaxScriptedSpeed, "m/s");
    p.phase = r.numberOr(n, f, "phase", 0.0);
  }
  const YAML::Node path = r.require(n, f, "path");
  if (!path.IsSequence() || path.size() == 0) r.fail(f + ".path", "expected a list of [x, y]");
  for (size_t i = 0; i < path.size(); ++i)
    p.path.push_back(r.vec2(path[i], Reader::index(f + ".path", i)));
  if (p.mode != PathMode::kStatic && p.path.size() < 2)
    r.fail(f + ".path", "a walking person needs at least two waypoints");
  if (n["color"]) p.color = r.color(n["color"], f + ".color");
  return p;
}

// Every waypoint must leave room for the person's body: a social person could not reach one
// inside an obstacle, and a scripted one would stand in it.
void checkWaypoints(const Reader& r, const PersonSpec& p, const std::string& f,
                    const std::vector<BoxSpec>& boxes) {
  for (size_t k = 0; k < p.path.size(); ++k) {
    for (const auto& b : boxes) {
      if (circleBoxDistance(p.path[k], b) < p.radius)
        r.fail(
            Reader::index(f + ".path", k),
            "waypoint of '" + p.name + "' lies inside (or within its radius of) '" + b.name + "'");
    }
  }
}

// Every start the reset can draw (the start +- random_xy in x and y, +- random_theta in
// heading) must lie in the room, clear of every box and of every person standing there at
// t = 0. Checked on a grid of 9 x 9 positions (the box's corners and edges included) and
// 3 headings: a world that passes is one the simulator can reset into.
void checkStartRegion(const Reader& r, const WorldConfig& w, const Reachability& reach) {
  const int n = w.start.random_xy > 0.0 ? 9 : 1;
  const int m = w.start.random_theta > 0.0 ? 3 : 1;
  const RobotFootprint fp;
  const std::vector<Vec2> people = Crowd::initialPositions(w.people);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < m; ++k) {
        const auto offset = [](int idx, int count, double half) {
          return count > 1 ? half * (2.0 * idx / (count - 1) - 1.0) : 0.0;
        };
        const Pose2D p{w.start.pose.x + offset(i, n, w.start.random_xy),
                       w.start.pose.y + offset(j, n, w.start.random_xy),
                       w.start.pose.theta + offset(k, m, w.start.random_theta)};
        const std::string field =
            n > 1 && (i != n / 2 || j != n / 2) ? "start.random_xy" : "start.random_theta";
        const std::string where = "a randomised start (" + Reader::text(p.x) + ", " +
                                  Reader::text(p.y) + ", " + Reader::text(p.theta) + ") ";
        if (!reach.reachedAt({p.x, p.y}))
          r.fail(field, where +
                            "is outside the room or closer to a wall or obstacle than the "
                            "robot's half width");
        for (const auto& b : w.boxes)
          if (robotOverlapsBox(p, fp, b)) r.fail(field, where + "overlaps '" + b.name + "'");
        BoxSpec body;
        body.center = {p.x, p.y};
        body.size_x = fp.length;
        body.size_y = fp.width;
        body.yaw = p.theta;
        for (size_t q = 0; q < people.size(); ++q) {
          if (circleBoxDistance(people[q], body) < w.people[q].radius)
            r.fail(Reader::index("people", q) + ".path[0]",
                   "'" + w.people[q].name + "' stands on " + where + "at t = 0 (start +- " +
                       "random_xy): the simulator could not start an episode there");
        }
      }
    }
  }
}

void validate(const Reader& r, const WorldConfig& w) {
  std::set<std::string> names;
  auto unique = [&](const std::string& name, const std::string& f) {
    if (!names.insert(name).second) r.fail(f + ".name", "duplicate name '" + name + "'");
  };
  for (size_t i = 0; i < w.boxes.size(); ++i) unique(w.boxes[i].name, Reader::index("boxes", i));
  for (size_t i = 0; i < w.targets.size(); ++i) {
    const auto& t = w.targets[i];
    const std::string f = Reader::index("targets", i);
    unique(t.name, f);
    for (const auto& b : w.boxes) {
      if (circleBoxDistance(t.center, b) < t.radius)
        r.fail(f + ".center", "target '" + t.name + "' overlaps '" + b.name + "'");
    }
    for (size_t j = 0; j < i; ++j) {
      const auto& o = w.targets[j];
      if (std::hypot(t.center.x - o.center.x, t.center.y - o.center.y) < t.radius + o.radius)
        r.fail(f + ".center", "target '" + t.name + "' overlaps target '" + o.name + "'");
    }
  }
  for (size_t i = 0; i < w.people.size(); ++i) {
    unique(w.people[i].name, Reader::index("people", i));
    checkWaypoints(r, w.people[i], Reader::index("people", i), w.boxes);
  }
  const RobotFootprint fp;
  for (const auto& b : w.boxes) {
    if (robotOverlapsBox(w.start.pose, fp, b))
      r.fail("start", "start pose overlaps '" + b.name + "'");
  }
  // The robot's half width: narrower gaps cannot be passed whatever the heading.
  const Reachability reach = reachability(w, 0.5 * fp.width);
  if (!reach.start_free)
    r.fail("start",
           "outside the room, or closer to a wall or obstacle than the robot's half "
           "width (" +
               Reader::text(0.5 * fp.width) + " m)");
  if (!reach.enclosed)
    r.fail("start",
           "outside the room, or the walls do not close it: the robot can drive out "
           "of the world");
  checkStartRegion(r, w, reach);
  for (size_t i = 0; i < w.targets.size(); ++i) {
    if (!reach.target_reachable[i])
      r.fail(Reader::index("targets", i) + ".center",
             "target '" + w.targets[i].name + "' is outside the room or unreachable from the " +
                 "start (no path for the robot, " + Reader::text(fp.width) + " m wide)");
  }
}

}  // namespace

WorldConfig loadWorldString(const std::string& yaml_text, const std::string& source) {
  const Reader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw WorldFileError(source + ": YAML syntax error: " + e.what());
  }
  r.checkKeys(root, "",
              {"name", "floor_color", "walls", "obstacles", "targets", "people", "start"});
  WorldConfig w;
  w.source = source;
  w.name = r.string(root, "", "name");
  if (root["floor_color"]) w.floor_color = r.color(root["floor_color"], "floor_color");

  const YAML::Node walls = r.require(root, "", "walls");
  if (!walls.IsSequence() || walls.size() == 0) r.fail("walls", "expected a non-empty list");
  for (size_t i = 0; i < walls.size(); ++i)
    w.boxes.push_back(readBox(r, walls[i], Reader::index("walls", i), true, {150, 150, 160}));
  if (root["obstacles"]) {
    const YAML::Node obs = root["obstacles"];
    if (!obs.IsSequence()) r.fail("obstacles", "expected a list");
    for (size_t i = 0; i < obs.size(); ++i)
      w.boxes.push_back(readBox(r, obs[i], Reader::index("obstacles", i), false, {140, 90, 50}));
  }

  const YAML::Node targets = r.require(root, "", "targets");
  if (!targets.IsSequence() || targets.size() == 0) r.fail("targets", "expected a non-empty list");
  if (targets.size() > 255) r.fail("targets", "at most 255 targets");
  for (size_t i = 0; i < targets.size(); ++i) {
    const std::string f = Reader::index("targets", i);
    const YAML::Node n = targets[i];
    r.checkKeys(n, f, {"name", "center", "radius", "color"});
    TargetSpec t;
    t.name = r.string(n, f, "name");
    t.center = r.vec2(r.require(n, f, "center"), f + ".center");
    t.radius = n["radius"] ? r.positive(n, f, "radius") : t.radius;
    r.size(t.radius, f + ".radius", kMaxLength);
    t.color = r.color(r.require(n, f, "color"), f + ".color");
    w.targets.push_back(t);
  }

  if (root["people"]) {
    const YAML::Node people = root["people"];
    if (!people.IsSequence()) r.fail("people", "expected a list");
    if (people.size() > kMaxPeople)
      r.fail("people", "at most " + std::to_string(kMaxPeople) + " people, got " +
                           std::to_string(people.size()));
    for (size_t i = 0; i < people.size(); ++i)
      w.people.push_back(readPerson(r, people[i], Reader::index("people", i)));
  }

  const YAML::Node start = r.require(root, "", "start");
  r.checkKeys(start, "start", {"x", "y", "theta", "random_xy", "random_theta"});
  w.start.pose = {r.coordinate(r.require(start, "start", "x"), "start.x"),
                  r.coordinate(r.require(start, "start", "y"), "start.y"),
                  r.number(start, "start", "theta")};
  if (std::abs(w.start.pose.theta) > kMaxAngle) r.fail("start.theta", "must be within +-2 pi rad");
  w.start.random_xy = r.numberOr(start, "start", "random_xy", 0.0);
  w.start.random_theta = r.numberOr(start, "start", "random_theta", 0.0);
  if (w.start.random_xy < 0 || w.start.random_xy > kMaxRandomXy)
    r.fail("start.random_xy", "must be in [0, " + Reader::text(kMaxRandomXy) + "] m");
  if (w.start.random_theta < 0 || w.start.random_theta > kPi)
    r.fail("start.random_theta", "must be in [0, pi] rad");

  validate(r, w);
  return w;
}

WorldConfig loadWorldFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw WorldFileError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return loadWorldString(ss.str(), path);
}

}  // namespace ekf_dqn_sim
