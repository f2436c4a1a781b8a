// The person-near network run by OpenCV's DNN module on the CPU.
#pragma once

#include <opencv2/dnn.hpp>

#include "ekf_dqn_safety/model_info.h"
#include "ekf_dqn_safety/preprocess.h"

namespace ekf_dqn_safety {

class PersonClassifier {
 public:
  // Loads the ONNX graph and runs it once on a blank frame, so a missing, unreadable or
  // wrong-shape model fails here, at start-up, with a ModelError that says which.
  explicit PersonClassifier(ModelInfo info);
  // p(person near) of a blob from makeBlob().
  float pNear(const cv::Mat& blob);
  // Both class probabilities (not near, near), for parity checks against PyTorch.
  cv::Mat probabilities(const cv::Mat& blob);
  const ModelInfo& info() const { return info_; }

 private:
  ModelInfo info_;
  cv::dnn::Net net_;
};

}  // namespace ekf_dqn_safety
