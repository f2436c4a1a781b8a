// The baseline: OpenCV's HOG + linear SVM people detector (Dalal and Triggs), whose weights
// ship inside OpenCV. It finds upright people at least 128 px tall in the image it scans; an
// image smaller than its 64 x 128 window (the simulator's 80 x 60 camera) is enlarged first.
#pragma once

#include <opencv2/objdetect.hpp>

#include "ekf_dqn_safety/box_person_locator.h"

namespace ekf_dqn_safety {

struct HogConfig {
  // The image is scaled to this width before the scan (0 = as it comes): the scan's cost
  // grows with the pixel count, and people shorter than 128 px after scaling are missed.
  int scan_width = 0;
  double hit_threshold = 0.0;  // SVM margin a window needs
  double scale = 1.05;         // pyramid step
  int stride = 8;              // window stride, px
  // detectMultiScale's weights are SVM margins; score = margin / (margin + score_margin)
  // maps them to [0, 1) for PersonPoint::confidence.
  double score_margin = 1.0;
  double score_threshold = 0.0;  // on that score
  // The detection window holds a margin around the person (its training windows centre a
  // person about 96 px tall in 64 x 128), so the box is shrunk by these fractions of its
  // width and height on each side to hug the person, as an annotation does.
  double inset_x = 0.2, inset_y = 0.1;
};

class HogPersonLocator : public BoxPersonLocator {
 public:
  HogPersonLocator(HogConfig config, CameraGeometry camera);
  std::vector<PersonBox> detect(const cv::Mat& bgr) override;
  std::string name() const override;

 private:
  HogConfig config_;
  cv::HOGDescriptor hog_;
};

}  // namespace ekf_dqn_safety
