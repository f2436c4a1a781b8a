// Hand-annotated photos and video frames (test/fixtures/people_frames.yaml) turned into
// RGB-D frames: the image as the camera driver would give it (rgb8) and a synthetic depth
// image that puts each annotated person at its own range. The tests, the accuracy tool
// and the bench of the box detectors all read them.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "ekf_dqn_safety/preprocess.h"

namespace ekf_dqn_safety {

struct AnnotatedPerson {
  cv::Rect2d box;      // pixels of the frame
  double depth = 0.0;  // m, the synthetic range inside the box
};

struct AnnotatedFrame {
  std::string name;
  cv::Mat rgb;    // CV_8UC3, RGB order
  cv::Mat depth;  // CV_32F, metres
  std::vector<AnnotatedPerson> people;
  double background_depth = 0.0;
};

// Reads the YAML and the images and video frames it names. Throws std::runtime_error naming
// the file that is missing or unreadable.
std::vector<AnnotatedFrame> loadAnnotatedFrames(const std::string& yaml_path);

// A view of the frame's buffers (valid while the frame lives), rgb8 + 32FC1.
FrameView frameView(const AnnotatedFrame& f);

}  // namespace ekf_dqn_safety
