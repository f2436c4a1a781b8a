// The world file (config/worlds/*.yaml) as data, and its strict loader.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "ekf_dqn_sim/types.h"

namespace ekf_dqn_sim {

// A box standing on the floor, rotated about z only (walls and obstacles).
struct BoxSpec {
  std::string name;
  Vec2 center;
  double size_x = 0.0, size_y = 0.0, size_z = 0.0;
  double yaw = 0.0;
  Rgb color{128, 128, 128};
  bool is_wall = true;  // false: obstacle; both end the episode on contact
};

struct TargetSpec {
  std::string name;  // colour name: "green", "white", "black"
  Vec2 center;
  double radius = 0.35;
  Rgb color{0, 0, 0};
};

enum class PathMode { kStatic, kLoop, kReverse };

// A person is a vertical capsule standing on the floor, walking its polyline at
// constant speed; the position is a closed-form function of episode time so a
// run stays a function of seed+config.
struct PersonSpec {
  std::string name;
  double radius = 0.2;
  double height = 1.75;
  double speed = 0.0;
  double phase = 0.0;  // metres along the path at t = 0
  PathMode mode = PathMode::kStatic;
  std::vector<Vec2> path;
  Rgb color{200, 120, 90};
};

struct StartSpec {
  Pose2D pose;
  // Half-widths of the uniform box the randomised start is drawn from.
  double random_xy = 0.0;
  double random_theta = 0.0;
};

struct WorldConfig {
  std::string name;
  std::string source;  // file it was loaded from, for messages
  Rgb floor_color{180, 180, 170};
  std::vector<BoxSpec> boxes;
  std::vector<TargetSpec> targets;
  std::vector<PersonSpec> people;
  StartSpec start;
};

class WorldFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws WorldFileError naming the file and the field on any problem: missing
// or unknown key, wrong type, non-positive size, target or start inside a box.
WorldConfig loadWorldFile(const std::string& path);
// Same, from YAML text; `source` is used in messages.
WorldConfig loadWorldString(const std::string& yaml_text, const std::string& source);

}  // namespace ekf_dqn_sim
