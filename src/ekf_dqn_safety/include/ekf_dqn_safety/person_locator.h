// Where people are in one RGB-D frame: the interface every perception backend implements
// (the network trained on simulated people, the COCO person detector for real cameras),
// and the pinhole geometry that turns an image column and a depth into a point in
// base_link. The decision layer (speed and separation monitoring) only sees the points.
#pragma once

#include <string>
#include <vector>

#include "ekf_dqn_safety/preprocess.h"

namespace ekf_dqn_safety {

// A person seen in a frame, on the floor plane of base_link (x forward, y left), metres.
struct PersonPoint {
  double x = 0.0, y = 0.0;
  double confidence = 1.0;  // the backend's score in [0, 1]
};

// The camera as mounted on the robot: horizontal pinhole intrinsics in pixels and the
// optical centre's position in base_link (the camera looks along base_link's x axis).
struct CameraGeometry {
  double fx = 0.0, cx = 0.0;            // pixels
  double mount_x = 0.0, mount_y = 0.0;  // m
  int width = 0;                        // the image width fx and cx are for; 0 = not known
  // From a horizontal field of view and an image width (the simulator's camera model).
  static CameraGeometry fromFov(double hfov_deg, int width, double mount_x, double mount_y);
  // The same camera delivering images `new_width` pixels wide (a driver's other resolution):
  // the field of view stays, so fx and the pixel-edge position of the centre scale.
  CameraGeometry scaledTo(int new_width) const;
  // Image column u (pixels, may be fractional) at depth z along the optical axis (m).
  PersonPoint toBase(double u, double z) const;
  // Bearing in base_link of column u seen from the optical centre, rad (left positive).
  double bearing(double u) const;
};

class PersonLocator {
 public:
  virtual ~PersonLocator() = default;
  // Person points of a frame that passed frameProblem(); throws ModelError when the
  // backend cannot run (the node then brakes, fail-safe).
  virtual std::vector<PersonPoint> locate(const FrameView& frame) = 0;
  // What the node reports in safety/status: e.g. "columns:person_columns.onnx".
  virtual std::string name() const = 0;
  // The frame's person score for safety/status (p_person_near): by default the highest
  // confidence among the points locate() just returned.
  virtual float frameScore(const std::vector<PersonPoint>& found) const;
};

}  // namespace ekf_dqn_safety
