// How detected boxes compare with annotated ones: intersection over union and a greedy
// one-to-one matching, the usual rule of detection benchmarks (PASCAL VOC).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "ekf_dqn_safety/box_person_locator.h"

namespace ekf_dqn_safety {

double iou(const cv::Rect2d& a, const cv::Rect2d& b);

struct BoxMatching {
  // For each annotated box, the index of the detection matched to it, or -1.
  std::vector<int> truth_to_found;
  int true_positives = 0, false_positives = 0, false_negatives = 0;
};

// Detections in order of falling score each take the unmatched annotated box they overlap
// most, when that overlap reaches min_iou; a detection left without one is a false positive.
BoxMatching matchBoxes(const std::vector<cv::Rect2d>& truth, const std::vector<PersonBox>& found,
                       double min_iou = 0.5);

}  // namespace ekf_dqn_safety
