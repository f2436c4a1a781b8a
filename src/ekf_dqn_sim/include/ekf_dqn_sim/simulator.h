// The ROS-free simulator: one call to step() is one control tick.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ekf_dqn_sim/camera.h"
#include "ekf_dqn_sim/crowd.h"
#include "ekf_dqn_sim/diff_drive.h"
#include "ekf_dqn_sim/mission.h"
#include "ekf_dqn_sim/physics_world.h"
#include "ekf_dqn_sim/sensors.h"
#include "ekf_dqn_sim/world_config.h"

namespace ekf_dqn_sim {

struct SimConfig {
  double control_period = 0.1;  // s of sim time per tick
  int substeps = 5;             // fixed Bullet steps per tick
  uint32_t max_steps = 600;     // ticks before a timeout
  RobotParams robot;
  GpsConfig gps;
  ImuConfig imu;
  OdomConfig odom;
  SonarConfig sonar;
  CameraConfig camera;
  // Uncertainty reported with the start pose (initialpose covariance).
  double start_sigma_xy = 0.05, start_sigma_theta = 0.05;
  // Report the start pose with a N(0, start_sigma_*) error drawn per episode (its own
  // stream), as an operator's pose estimate would be, instead of the exact start.
  bool initialpose_noise = false;
  // People stop walking while their next step would touch the robot, and go on once it
  // has moved out of their way (as people do), instead of walking through a standing
  // robot. false: every person follows the closed-form path of people.h.
  bool people_yield = false;
};

// A SimConfig value outside its allowed range. param() is the parameter's name
// relative to simulator_node's private namespace (e.g. "gps/dropout"), so the
// node can report the resolved name; what() is "<param> <reason>".
class ConfigError : public std::invalid_argument {
 public:
  ConfigError(const std::string& param, const std::string& reason)
      : std::invalid_argument(param + " " + reason), param_(param), reason_(reason) {}
  const std::string& param() const { return param_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string param_, reason_;
};

// Checks every SimConfig value against its range (README, "Parameters"): NaN and
// Inf are rejected everywhere, sigmas >= 0, probabilities in [0, 1], rates in
// (0, 1 / control_period], min < max ranges, FOVs in (0, 180) deg, ... Throws
// ConfigError on the first violation. The Simulator constructor calls it.
void validate(const SimConfig& c);

struct TickOutput {
  MissionState mission;
  Pose2D truth;
  Pose2D start_estimate;  // the start pose as reported at tick 0 (initialpose)
  BodyTwist truth_twist;  // from the pose change over the tick
  WheelSpeeds applied;    // wheel speeds applied during the tick that ended now
  std::optional<GpsFix> gps;
  std::optional<ImuSample> imu;
  std::optional<OdomSample> odom;
  std::optional<SonarScan> sonar;
  bool camera_due = false;
};

struct ResetResult {
  bool ok = false;
  std::string message;
  Pose2D start;
};

class Simulator {
 public:
  Simulator(WorldConfig world, SimConfig config);

  // Starts an episode at tick 0; every noise stream derives from `seed`. A
  // rejected start (not finite, overlapping a box or person) changes nothing.
  ResetResult reset(uint64_t seed, bool randomize_start = false,
                    const std::optional<Pose2D>& start = std::nullopt);
  // Applies the wheel speeds for one tick; ignored once the episode is done.
  void step(const WheelSpeeds& wheels);

  const TickOutput& output() const { return out_; }
  // Renders the (noisy) frame of the current tick; false when not due.
  bool renderCamera(RgbdFrame& frame) const;
  void renderCameraExact(RgbdFrame& frame) const;

  const WorldConfig& world() const { return world_; }
  const SimConfig& config() const { return cfg_; }
  uint64_t seed() const { return seed_; }
  // Where the scripted people stand at episode time t when nobody waits (closed form);
  // social people at their first waypoint.
  std::vector<Vec2> peopleAt(double t) const;
  // Where the people stand at the current tick, and how fast they walk (m/s, map frame).
  const std::vector<Vec2>& people() const { return crowd_.positions(); }
  const std::vector<Vec2>& peopleVelocities() const { return crowd_.velocities(); }

  // NaN, Inf and |w| > max_wheel_speed are rejected with a reason.
  static bool validCommand(const WheelSpeeds& w, const RobotParams& r, std::string* why);

 private:
  bool poseFree(const Pose2D& p, std::string* why) const;
  BoxSpec robotFootprint(const Pose2D& p) const;
  // Surface distance from the base to the nearest person now (-1 without people), and that
  // person's index.
  double nearestPerson(const Pose2D& robot, size_t* index) const;
  // The robot's velocity toward person i at the point of its body nearest to them (m/s).
  double speedToward(size_t i, const Pose2D& robot, const BodyTwist& twist) const;
  void measure(const BodyTwist& previous);

  WorldConfig world_;
  SimConfig cfg_;
  Crowd crowd_;
  PhysicsWorld physics_;
  Mission mission_;
  RayCaster caster_;
  GpsModel gps_;
  ImuModel imu_;
  OdomModel odom_;
  SonarModel sonar_;
  int gps_every_, imu_every_, odom_every_, sonar_every_, camera_every_;
  uint64_t seed_ = 0;
  TickOutput out_;
};

}  // namespace ekf_dqn_sim
