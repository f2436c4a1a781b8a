// Every person of a world over an episode: scripted people on their closed-form paths
// (people.h), optionally waiting for a robot in their way, and social-force walkers
// (social_force.h) going from waypoint to waypoint. ROS-free, deterministic per seed.
#pragma once

#include <cstdint>
#include <vector>

#include "ekf_dqn_sim/rng.h"
#include "ekf_dqn_sim/social_force.h"
#include "ekf_dqn_sim/world_config.h"

namespace ekf_dqn_sim {

class Crowd {
 public:
  // people_yield: scripted people stop while their next step would touch the robot.
  Crowd(const WorldConfig& world, bool people_yield, SocialForceParams params = {});

  // Everyone back at t = 0; random routes draw from `seed`.
  void reset(uint64_t seed);
  // One physics substep of dt ending at episode time t, with the robot as it is now.
  void step(double t, double dt, const RobotBody& robot);
  // End of the tick at time t: scripted people stand where their closed form puts them at t
  // (bit for bit the pre-social simulator), everybody else where the substeps left them.
  void endTick(double t);

  const std::vector<Vec2>& positions() const { return positions_; }
  // m/s, per person (scripted: zero while standing or waiting).
  const std::vector<Vec2>& velocities() const { return velocities_; }
  // Where every person stands at t = 0 of an episode, whatever the seed.
  static std::vector<Vec2> initialPositions(const std::vector<PersonSpec>& people);

 private:
  struct SocialState {
    size_t target = 0;   // index into the path of the waypoint walked to
    int direction = 1;   // reverse route: +1 forward, -1 back
    double waiting = 0;  // s still to stand at the current waypoint
    bool triggered = false;
    bool finished = false;  // once: the last waypoint is reached
    Rng rng;
  };

  void stepScripted(size_t i, double t, double dt, const BoxSpec& robot);
  void stepSocial(double dt, const RobotBody& robot);
  Vec2 desiredVelocity(size_t i, SocialState& s, double dt, const RobotBody& robot);
  void advanceWaypoint(size_t i, SocialState& s);

  std::vector<PersonSpec> people_;
  std::vector<BoxSpec> boxes_;
  std::vector<BoxShape> shapes_;
  bool people_yield_;
  SocialForceParams params_;
  std::vector<size_t> social_;      // indices of the social people
  std::vector<double> walked_;      // scripted: seconds of walking so far
  std::vector<SocialState> state_;  // per person (used by social ones)
  std::vector<Walker> walkers_;     // every person as the social force sees them
  std::vector<Vec2> positions_, velocities_;
};

}  // namespace ekf_dqn_sim
