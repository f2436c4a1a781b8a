// RGB-D camera: an exact ray caster over the world's own primitives (yawed
// boxes, vertical capsules, floor discs, floor plane). A Bullet rayTest per
// pixel is ~1.3 us; the planar robot keeps the camera level, so every column
// shares one horizontal ray and each primitive is clipped once per column,
// leaving a few multiply-adds per pixel.
#pragma once

#include <cstdint>
#include <vector>

#include "ekf_dqn_sim/rng.h"
#include "ekf_dqn_sim/world_config.h"

namespace ekf_dqn_sim {

struct CameraConfig {
  bool enabled = true;
  double rate_hz = 10.0;
  int width = 80, height = 60;
  double hfov_deg = 57.0, vfov_deg = 43.0;
  double mount_x = 0.10, mount_y = 0.0, mount_z = 0.35;  // camera_link in base_link
  double min_depth = 0.5, max_depth = 4.5;               // Kinect working range; outside -> NaN
  double depth_noise_scale = 1.0;  // x sigma(z) = 1.2 mm + 1.9 mm * (z - 0.4)^2
  double hole_probability = 0.01;  // random missing pixels
  Rgb background{40, 40, 48};      // above the walls
};

struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

Intrinsics cameraIntrinsics(const CameraConfig& c);

struct RgbdFrame {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major rgb8
  std::vector<float> depth;  // metres along the optical axis, NaN = no reading
};

class RayCaster {
 public:
  RayCaster(const WorldConfig& world, const CameraConfig& cam);
  void setPeople(const std::vector<Vec2>& positions);
  std::size_t peopleCount() const { return people_.size(); }
  // Noise-free render from the robot pose; depth is exact, no range limits.
  // `person_mask`, when given, receives per pixel the index of the world person seen
  // there or -1: the ground truth the safety classifier's labels come from.
  void render(const Pose2D& robot, RgbdFrame& out,
              std::vector<int16_t>* person_mask = nullptr) const;
  // Distance from (ox, oy) at height z along the unit direction (dx, dy) to the first box
  // or person, or -1 when none lies within max_range: the sonar's echo, exact and a few
  // hundred times cheaper than a Bullet ray test against a capsule.
  double horizontalRange(double ox, double oy, double z, double dx, double dy,
                         double max_range) const;

 private:
  struct Box {
    double cx, cy, c, s, hx, hy, hz;
    Rgb color;
  };
  struct Capsule {
    double x, y, r, h;
    Rgb color;
  };
  struct Disc {
    double x, y, r;
    Rgb color;
  };
  CameraConfig cam_;
  Intrinsics k_;
  Rgb floor_;
  std::vector<Box> boxes_;
  std::vector<Capsule> people_;
  std::vector<Disc> discs_;
};

// Kinect-like degradation (Nguyen et al. 2012 axial noise, range limits and
// random holes) in place.
void applyDepthNoise(RgbdFrame& frame, const CameraConfig& cam, Rng& rng);

}  // namespace ekf_dqn_sim
