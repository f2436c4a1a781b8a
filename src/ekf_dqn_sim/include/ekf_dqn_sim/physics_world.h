// Bullet dynamics world: static boxes, the robot body, kinematic people.
// Bullet stays behind a pimpl so users of the core need no Bullet headers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ekf_dqn_sim/diff_drive.h"
#include "ekf_dqn_sim/world_config.h"

namespace ekf_dqn_sim {

struct Contact {
  bool obstacle = false;  // wall or obstacle
  bool person = false;
  std::string name;  // first object touched
};

class PhysicsWorld {
 public:
  PhysicsWorld(const WorldConfig& world, const RobotParams& robot);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  void placeRobot(const Pose2D& pose);
  void placePeople(const std::vector<Vec2>& positions);
  // One fixed substep: the body is given the chord velocity of the commanded
  // arc, so free motion matches the closed-form arc while contacts still push.
  void step(const BodyTwist& twist, double dt);

  Pose2D robotPose() const;
  Contact contact() const;

  // Closest hit along the segment, ignoring the robot; returns distance or -1.
  double rayDistance(double fx, double fy, double fz, double tx, double ty, double tz) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ekf_dqn_sim
