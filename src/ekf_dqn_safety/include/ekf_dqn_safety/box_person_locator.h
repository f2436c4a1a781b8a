// The step every box detector shares: a person's box in the image plus the depth inside it
// give one point in base_link. SSD and HOG differ only in how they find the boxes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "ekf_dqn_safety/person_locator.h"
#include "ekf_dqn_safety/preprocess.h"

namespace ekf_dqn_safety {

// A person's box in pixels of the frame, with the detector's score in [0, 1].
struct PersonBox {
  cv::Rect2d box;
  double score = 0.0;
};

// The rgb8 image of a frame as an 8-bit BGR Mat (what OpenCV's detectors expect), copied.
cv::Mat bgrImage(const FrameView& frame);

// The person's range: the median of the finite, positive depths in the central part of the
// box (the middle `central` fraction of its width and height). A box's corners hold the
// background more often than the person, and the median ignores the rest of the outliers.
// Nothing when that part holds no valid depth.
std::optional<double> boxDepth(const FrameView& frame, const cv::Rect2d& box, double central = 0.5);

class BoxPersonLocator : public PersonLocator {
 public:
  explicit BoxPersonLocator(CameraGeometry camera) : camera_(camera) {}
  // Boxes of the people in an 8-bit BGR image, already thresholded by score.
  virtual std::vector<PersonBox> detect(const cv::Mat& bgr) = 0;
  // detect() on the frame's image, then each box's centre column and depth through
  // CameraGeometry::toBase (the camera scaled to the frame's width: a box detector takes
  // any resolution). A box without valid depth yields no point: a range cannot be
  // made up, and the depth camera's own gaps are the node's business (frameProblem).
  std::vector<PersonPoint> locate(const FrameView& frame) override;
  const CameraGeometry& camera() const { return camera_; }

 private:
  CameraGeometry camera_;
};

}  // namespace ekf_dqn_safety
