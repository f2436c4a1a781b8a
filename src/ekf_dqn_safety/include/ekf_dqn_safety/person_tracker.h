// Tracks of people and of sonar returns the camera cannot label, with a constant-velocity
// Kalman filter each, in a frame fixed to the ground (the robot's own dead reckoning), so a
// person keeps their velocity when they leave the camera's view and the decision layer can
// predict where they walk. ROS-free.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "ekf_dqn_safety/person_locator.h"
#include "ekf_dqn_safety/ssm.h"

namespace ekf_dqn_safety {

struct Pose2 {
  double x = 0.0, y = 0.0, theta = 0.0;
};

// The robot's pose after driving `cmd` for dt seconds from `p` (an arc).
Pose2 integrate(const Pose2& p, const Twist2D& cmd, double dt);

struct TrackerConfig {
  double gate = 0.6;           // m: a detection farther than this from every track starts one
  double timeout = 1.0;        // s without a detection before a track is dropped
  double accel_sigma = 2.0;    // m/s^2, how hard people change velocity (process noise)
  double camera_sigma = 0.15;  // m, error of a camera person point
  double sonar_sigma = 0.05;   // m, error of a sonar return
};

void checkTrackerConfig(const TrackerConfig& c);

struct Track {
  int id = 0;
  ObstacleKind kind = ObstacleKind::kUnknown;
  Eigen::Vector4d state = Eigen::Vector4d::Zero();  // x, y, vx, vy in the ground frame
  Eigen::Matrix4d cov = Eigen::Matrix4d::Identity();
  double last_seen = 0.0;
  int hits = 0;
};

class PersonTracker {
 public:
  explicit PersonTracker(TrackerConfig c);
  // The robot was at `pose` (ground frame) at `stamp`. `people`: camera person points;
  // `unlabelled`: sonar returns outside what the camera can see; `sonar_in_view`: sonar
  // returns the camera could label (they only refine person tracks, never from behind
  // the person). All in base_link. Detections stamped a little older than the tracks are
  // carried on along each track's velocity, without turning the tracks' time back; older
  // by more than `timeout` (the clock was reset) they clear the tracks first. An update
  // without detections never does: it only predicts to a later stamp.
  void update(double stamp, const Pose2& pose, const std::vector<PersonPoint>& people,
              const std::vector<PersonPoint>& unlabelled,
              const std::vector<PersonPoint>& sonar_in_view);
  // Every track in base_link at `pose`, velocities over the ground in base_link axes.
  std::vector<Obstacle> around(const Pose2& pose) const;
  const std::vector<Track>& tracks() const { return tracks_; }
  void reset();

 private:
  void predict(double stamp);
  // Nearest-first association of detections (ground frame) to tracks allowed by
  // `eligible(track, detection)`;
  // returns, per detection, the index of the track it updated or -1.
  template <typename Eligible>
  std::vector<int> associate(const std::vector<Eigen::Vector2d>& points, double sigma,
                             Eligible eligible);
  void correct(Track& t, const Eigen::Vector2d& z, double sigma, double stamp);
  // Detection z of the current update, moved on to the tracks' time along t's velocity.
  Eigen::Vector2d carried(const Track& t, const Eigen::Vector2d& z) const;
  void start(const Eigen::Vector2d& z, ObstacleKind kind, double sigma, double stamp);

  TrackerConfig cfg_;
  std::vector<Track> tracks_;
  double stamp_ = 0.0;
  double lag_ = 0.0;   // s the current update's detections are older than the tracks
  double seen_ = 0.0;  // their own stamp
  bool started_ = false;
  int next_id_ = 0;
};

}  // namespace ekf_dqn_safety
