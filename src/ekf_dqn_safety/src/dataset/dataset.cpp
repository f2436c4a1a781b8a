#include "ekf_dqn_safety/dataset.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ekf_dqn_sim/rng.h"

namespace ekf_dqn_safety {

using ekf_dqn_sim::BoxSpec;
using ekf_dqn_sim::PersonSpec;
using ekf_dqn_sim::Pose2D;
using ekf_dqn_sim::Rgb;
using ekf_dqn_sim::Rng;
using ekf_dqn_sim::streamSeed;
using ekf_dqn_sim::Vec2;
using ekf_dqn_sim::WorldConfig;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Half the Pioneer's footprint diagonal, rounded up: no person or box closer to base_link.
constexpr double kRobotRadius = 0.32;
constexpr int kMaxAttempts = 200;

double uniform(Rng& r, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(r);
}
int uniformInt(Rng& r, int a, int b) { return std::uniform_int_distribution<int>(a, b)(r); }
Rgb randomColor(Rng& r, int lo, int hi) {
  return {static_cast<uint8_t>(uniformInt(r, lo, hi)), static_cast<uint8_t>(uniformInt(r, lo, hi)),
          static_cast<uint8_t>(uniformInt(r, lo, hi))};
}

double boxDistance(const BoxSpec& b, const Vec2& p) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double rx = p.x - b.center.x, ry = p.y - b.center.y;
  const double lx = c * rx + s * ry, ly = -s * rx + c * ry;
  return std::hypot(std::max(std::abs(lx) - b.size_x / 2, 0.0),
                    std::max(std::abs(ly) - b.size_y / 2, 0.0));
}

double clearance(const WorldConfig& w, const Vec2& p) {
  double d = 1e9;
  for (const auto& b : w.boxes) d = std::min(d, boxDistance(b, p));
  return d;
}

struct Bounds {
  double x0, y0, x1, y1;
};

// The walls' bounding box: every world here is one room.
Bounds roomBounds(const WorldConfig& w) {
  Bounds b{1e9, 1e9, -1e9, -1e9};
  for (const auto& box : w.boxes) {
    if (!box.is_wall) continue;
    b.x0 = std::min(b.x0, box.center.x - box.size_x / 2);
    b.y0 = std::min(b.y0, box.center.y - box.size_y / 2);
    b.x1 = std::max(b.x1, box.center.x + box.size_x / 2);
    b.y1 = std::max(b.y1, box.center.y + box.size_y / 2);
  }
  return b;
}

PersonSpec randomPerson(Rng& r, const Vec2& at) {
  PersonSpec p;
  p.name = "person";
  p.radius = uniform(r, 0.15, 0.28);
  p.height = uniform(r, 1.1, 1.95);
  p.color = randomColor(r, 0, 255);
  p.path = {at};
  return p;
}

bool freeForPerson(const WorldConfig& w, const Bounds& b, const Pose2D& robot,
                   const PersonSpec& p) {
  const Vec2 c = p.path.front();
  if (c.x < b.x0 + p.radius || c.x > b.x1 - p.radius || c.y < b.y0 + p.radius ||
      c.y > b.y1 - p.radius)
    return false;
  if (clearance(w, c) < p.radius) return false;
  if (std::hypot(c.x - robot.x, c.y - robot.y) < kRobotRadius + p.radius) return false;
  for (const auto& q : w.people) {
    const Vec2 o = q.path.front();
    if (std::hypot(c.x - o.x, c.y - o.y) < p.radius + q.radius) return false;
  }
  return true;
}

// Column-bin labels from the noise-free render: the mask says whose pixel it is, the exact
// depth says whether the camera would have measured it.
void labelColumns(const DatasetConfig& cfg, const std::vector<int16_t>& mask, LabelledFrame& f) {
  const int w = f.frame.width, h = f.frame.height, bins = cfg.column_bins;
  std::vector<int> count(static_cast<size_t>(bins), 0);
  f.column_person.assign(static_cast<size_t>(bins), 0);
  f.column_depth.assign(static_cast<size_t>(bins), -1.0f);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const size_t k = static_cast<size_t>(v * w + u);
      const float z = f.frame.depth[k];
      if (mask[k] < 0 || !(z >= cfg.camera.min_depth && z <= cfg.camera.max_depth)) continue;
      const size_t b = static_cast<size_t>(u * bins / w);
      ++count[b];
      if (f.column_depth[b] < 0 || z < f.column_depth[b]) f.column_depth[b] = z;
    }
  for (size_t b = 0; b < count.size(); ++b) {
    f.column_person[b] = count[b] >= cfg.column_min_pixels;
    if (!f.column_person[b]) f.column_depth[b] = -1.0f;
  }
}

}  // namespace

const char* sceneName(Scene s) {
  switch (s) {
    case Scene::kNear:
      return "near";
    case Scene::kFar:
      return "far";
    case Scene::kEmpty:
      return "empty";
    case Scene::kBeside:
      return "beside";
    case Scene::kOccluded:
      return "occluded";
  }
  return "?";
}

WorldConfig randomRoom(std::uint64_t seed) {
  Rng r(streamSeed(seed, "room"));
  WorldConfig w;
  w.name = "room_" + std::to_string(seed);
  w.source = "generated";
  const double width = uniform(r, 4.0, 10.0), depth = uniform(r, 4.0, 9.0);
  const double wall_h = uniform(r, 0.8, 2.5);
  const Rgb wall_color = randomColor(r, 110, 235);
  const int base = uniformInt(r, 90, 200);
  w.floor_color = {static_cast<uint8_t>(std::clamp(base + uniformInt(r, -20, 20), 0, 255)),
                   static_cast<uint8_t>(std::clamp(base + uniformInt(r, -20, 20), 0, 255)),
                   static_cast<uint8_t>(std::clamp(base + uniformInt(r, -20, 20), 0, 255))};
  auto wall = [&](const char* name, double x, double y, double sx, double sy) {
    BoxSpec b;
    b.name = name;
    b.center = {x, y};
    b.size_x = sx, b.size_y = sy, b.size_z = wall_h;
    b.color = wall_color;
    b.is_wall = true;
    w.boxes.push_back(b);
  };
  wall("wall_south", 0, -depth / 2, width + 0.1, 0.1);
  wall("wall_north", 0, depth / 2, width + 0.1, 0.1);
  wall("wall_west", -width / 2, 0, 0.1, depth + 0.1);
  wall("wall_east", width / 2, 0, 0.1, depth + 0.1);
  const int obstacles = uniformInt(r, 1, 7);
  for (int i = 0; i < obstacles; ++i) {
    BoxSpec b;
    b.name = "obstacle_" + std::to_string(i);
    b.center = {uniform(r, -width / 2, width / 2), uniform(r, -depth / 2, depth / 2)};
    b.size_x = uniform(r, 0.2, 1.6), b.size_y = uniform(r, 0.2, 1.0),
    b.size_z = uniform(r, 0.3, 1.2);
    b.yaw = uniform(r, -kPi, kPi);
    b.color = randomColor(r, 20, 235);
    b.is_wall = false;
    w.boxes.push_back(b);
  }
  static const Rgb kTargetColors[] = {{0, 190, 0}, {250, 250, 250}, {15, 15, 15}};
  const int targets = uniformInt(r, 0, 3);
  for (int i = 0; i < targets; ++i) {
    ekf_dqn_sim::TargetSpec t;
    t.name = "target_" + std::to_string(i);
    t.center = {uniform(r, -width / 2, width / 2), uniform(r, -depth / 2, depth / 2)};
    t.radius = uniform(r, 0.25, 0.45);
    t.color = kTargetColors[uniformInt(r, 0, 2)];
    w.targets.push_back(t);
  }
  return w;
}

DatasetGenerator::DatasetGenerator(DatasetConfig config) : cfg_(std::move(config)) {
  if (cfg_.frames_per_world < 1) throw std::invalid_argument("frames_per_world must be >= 1");
  if (!(cfg_.near_distance > cfg_.min_distance && cfg_.max_distance > cfg_.near_distance))
    throw std::invalid_argument("need min_distance < near_distance < max_distance");
  if (cfg_.file_world_share > 0 && cfg_.file_worlds.empty())
    throw std::invalid_argument("file_world_share > 0 needs at least one world file");
  if (cfg_.column_bins < 1 || cfg_.column_bins > cfg_.camera.width || cfg_.column_min_pixels < 1)
    throw std::invalid_argument("need 1 <= column_bins <= camera width, column_min_pixels >= 1");
}

LabelledFrame DatasetGenerator::frame(int i) {
  const int world_index = i / cfg_.frames_per_world;
  Rng world_rng(streamSeed(cfg_.seed, "world", static_cast<std::uint64_t>(world_index)));
  WorldConfig base;
  if (uniform(world_rng, 0.0, 1.0) < cfg_.file_world_share) {
    base =
        cfg_.file_worlds[uniformInt(world_rng, 0, static_cast<int>(cfg_.file_worlds.size()) - 1)];
    base.people.clear();  // the world's own people stand where the sampler cannot label them
  } else {
    base = randomRoom(streamSeed(cfg_.seed, "room", static_cast<std::uint64_t>(world_index)));
  }
  const Bounds bounds = roomBounds(base);
  const double half_fov = cfg_.camera.hfov_deg * kDeg / 2;
  const int min_pixels = static_cast<int>(
      std::ceil(cfg_.min_visible_fraction * cfg_.camera.width * cfg_.camera.height));

  Rng rng(streamSeed(cfg_.seed, "frame", static_cast<std::uint64_t>(i)));
  const bool want_near = i % 2 == 0;
  Scene scene = Scene::kNear;
  if (!want_near) {
    const double u = uniform(rng, 0.0, 1.0);
    scene = u < 0.4   ? Scene::kFar
            : u < 0.6 ? Scene::kEmpty
            : u < 0.8 ? Scene::kBeside
                      : Scene::kOccluded;
  }

  std::vector<int16_t> mask;
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    WorldConfig w = base;
    Pose2D pose{uniform(rng, bounds.x0, bounds.x1), uniform(rng, bounds.y0, bounds.y1),
                uniform(rng, -kPi, kPi)};
    if (clearance(w, {pose.x, pose.y}) < kRobotRadius) continue;
    const double ct = std::cos(pose.theta), st = std::sin(pose.theta);
    const Vec2 cam{pose.x + ct * cfg_.camera.mount_x - st * cfg_.camera.mount_y,
                   pose.y + st * cfg_.camera.mount_x + ct * cfg_.camera.mount_y};
    auto ahead = [&](double surface_distance, double bearing, double radius) {
      const double range = surface_distance + radius;
      return Vec2{cam.x + range * std::cos(pose.theta + bearing),
                  cam.y + range * std::sin(pose.theta + bearing)};
    };

    bool placed = true;
    auto place = [&](double distance, double bearing) {
      PersonSpec p = randomPerson(rng, {0, 0});
      p.path = {ahead(distance, bearing, p.radius)};
      if (!freeForPerson(w, bounds, pose, p)) return placed = false;
      w.people.push_back(p);
      return true;
    };
    switch (scene) {
      case Scene::kNear:
        place(uniform(rng, cfg_.min_distance, cfg_.near_distance),
              uniform(rng, -half_fov - 10 * kDeg, half_fov + 10 * kDeg));
        break;
      case Scene::kFar: {
        const double hi = uniform(rng, 0.0, 1.0) < 0.5
                              ? std::min(cfg_.near_distance + 0.8, cfg_.max_distance)
                              : cfg_.max_distance;
        place(uniform(rng, cfg_.near_distance, hi), uniform(rng, -half_fov, half_fov));
        break;
      }
      case Scene::kEmpty:
        break;
      case Scene::kBeside: {
        const double side = uniform(rng, 0.0, 1.0) < 0.5 ? -1.0 : 1.0;
        place(uniform(rng, cfg_.min_distance, cfg_.near_distance),
              side * uniform(rng, half_fov + 20 * kDeg, kPi));
        break;
      }
      case Scene::kOccluded: {
        const double d = uniform(rng, 0.9, cfg_.near_distance + 0.5);
        const double bearing = uniform(rng, -half_fov * 0.6, half_fov * 0.6);
        BoxSpec b;
        b.name = "occluder";
        const double box_d = uniform(rng, 0.35, d - 0.45);
        b.center = ahead(box_d, bearing, 0.0);
        b.size_x = uniform(rng, 0.15, 0.4), b.size_y = uniform(rng, 0.7, 1.4);
        b.size_z = uniform(rng, 1.2, 2.2);
        b.yaw = pose.theta + bearing;
        b.color = randomColor(rng, 20, 235);
        b.is_wall = false;
        w.boxes.push_back(b);
        if (std::hypot(b.center.x - pose.x, b.center.y - pose.y) < kRobotRadius + 0.1)
          placed = false;
        if (placed) place(d, bearing);
        break;
      }
    }
    if (!placed) continue;
    // Bystanders anywhere in the room, including, by chance, near ones.
    const int extra = uniformInt(rng, 0, 3);
    for (int k = 0; k < extra; ++k) {
      PersonSpec p = randomPerson(
          rng, {uniform(rng, bounds.x0, bounds.x1), uniform(rng, bounds.y0, bounds.y1)});
      if (freeForPerson(w, bounds, pose, p)) w.people.push_back(p);
    }

    LabelledFrame out;
    ekf_dqn_sim::RayCaster caster(w, cfg_.camera);
    caster.render(pose, out.frame, &mask);
    std::vector<int> pixels(w.people.size(), 0);
    for (int16_t m : mask)
      if (m >= 0) ++pixels[static_cast<size_t>(m)];
    bool near = false, ambiguous = false;
    for (size_t k = 0; k < w.people.size(); ++k) {
      if (pixels[k] == 0) continue;
      const Vec2 c = w.people[k].path.front();
      const double d = std::hypot(c.x - cam.x, c.y - cam.y) - w.people[k].radius;
      ++out.people_visible;
      if (out.nearest_distance < 0 || d < out.nearest_distance)
        out.nearest_distance = d, out.nearest_pixels = pixels[k];
      if (d <= cfg_.near_distance) (pixels[k] >= min_pixels ? near : ambiguous) = true;
    }
    if (ambiguous && !near) {
      ++stats_.ambiguous_dropped;
      continue;
    }
    if (near != want_near) {
      ++stats_.rejected;
      continue;
    }
    labelColumns(cfg_, mask, out);
    Rng noise(streamSeed(cfg_.seed, "noise", static_cast<std::uint64_t>(i)));
    ekf_dqn_sim::applyDepthNoise(out.frame, cfg_.camera, noise);
    out.near = near;
    out.scene = scene;
    out.world = w.name;
    out.pose = pose;
    ++stats_.frames;
    if (near) ++stats_.near;
    return out;
  }
  throw std::runtime_error("dataset frame " + std::to_string(i) + ": no " + sceneName(scene) +
                           " scene found in world " + base.name + " after " +
                           std::to_string(kMaxAttempts) + " attempts");
}

}  // namespace ekf_dqn_safety
