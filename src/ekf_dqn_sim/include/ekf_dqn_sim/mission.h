// Targets visited in order and the episode's termination, with the Eq. 10
// quantities (distance to the active target and its decrease per tick).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ekf_dqn_sim/world_config.h"

namespace ekf_dqn_sim {

// A contact with a person is the robot's doing when the robot moved toward them faster than
// this (m/s); slower, the person walked into a (nearly) standing robot.
constexpr double kRobotCausedSpeed = 0.1;

// Same values as ekf_dqn_msgs/MissionStatus TERM_*.
enum class Termination : uint8_t {
  kNone = 0,
  kSuccess = 1,
  kCollision = 2,
  kPerson = 3,
  kTimeout = 4
};

struct MissionState {
  uint32_t tick = 0;
  uint8_t next_target = 0;
  uint8_t num_targets = 0;
  uint8_t targets_reached = 0;
  bool target_reached = false;  // during the tick that ended now
  double distance_to_target = 0.0;
  double progress = 0.0;  // dist_{k-1} - dist_k to the target active at t_{k-1}
  bool collided = false;
  bool hit_person = false;
  bool done = false;
  // Ground truth for the safety metrics, never a learner input. -1: the world has no people.
  double min_person_separation = -1.0;  // m, smallest base-to-person surface distance so far
  double contact_speed = 0.0;           // m/s, the robot's speed toward the person it touched
  bool robot_caused_contact = false;  // hit_person while driving toward them (> kRobotCausedSpeed)
  Termination termination = Termination::kNone;
  std::string reason;
  std::string nextTargetName(const std::vector<TargetSpec>& t) const {
    return next_target < t.size() ? t[next_target].name : "";
  }
};

class Mission {
 public:
  Mission(std::vector<TargetSpec> targets, uint32_t max_steps);
  void reset(const Vec2& robot);
  void beginTick();                     // remembers the active target and its distance
  bool checkTarget(const Vec2& robot);  // substep check; true once all are reached
  void collide(bool person, const std::string& what);
  // A contact with a person; `speed_toward` is the robot's velocity toward them (m/s).
  void collidePerson(const std::string& who, double speed_toward);
  // The current base-to-nearest-person surface distance (m), for the episode minimum.
  void observeSeparation(double separation);
  void endTick(const Vec2& robot);  // tick++, progress, distance, timeout
  const MissionState& state() const { return s_; }
  const std::vector<TargetSpec>& targets() const { return targets_; }
  double distanceTo(size_t target, const Vec2& p) const;

 private:
  std::vector<TargetSpec> targets_;
  uint32_t max_steps_;
  MissionState s_;
  uint8_t tick_target_ = 0;
  double tick_start_distance_ = 0.0;
};

}  // namespace ekf_dqn_sim
