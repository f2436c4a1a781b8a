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

// static, loop and reverse: scripted, a closed-form function of episode time (people.h);
// social: a social-force pedestrian (social_force.h) walking from waypoint to waypoint.
enum class PathMode { kStatic, kLoop, kReverse, kSocial };

// The order in which a social person visits its waypoints: loop (back to the first),
// reverse (back and forth), once (then stays at the last), random (a waypoint other than
// the current one, drawn from the episode's seed).
enum class Route { kLoop, kReverse, kOnce, kRandom };

// What only a social person has (world file keys route, wait, attention, trigger_distance).
struct SocialSpec {
  Route route = Route::kLoop;
  double wait = 0.0;       // s standing at each waypoint, the first one included
  double attention = 1.0;  // weight of the robot in the person's repulsion, 0..1
  // m: stand at the first waypoint until the robot's centre comes this close (0: from t = 0).
  double trigger_distance = 0.0;
};

// A person is a vertical capsule standing on the floor. Scripted people walk their polyline
// at constant speed; social people walk at the desired `speed` from waypoint to waypoint
// (`path`) and avoid walls, obstacles, each other and, by their attention, the robot.
struct PersonSpec {
  std::string name;
  double radius = 0.2;
  double height = 1.75;
  double speed = 0.0;  // m/s; social: the desired speed
  double phase = 0.0;  // metres along the path at t = 0 (scripted only)
  PathMode mode = PathMode::kStatic;
  std::vector<Vec2> path;
  Rgb color{200, 120, 90};
  SocialSpec social;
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
