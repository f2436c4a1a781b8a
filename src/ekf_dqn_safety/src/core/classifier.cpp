#include "ekf_dqn_safety/classifier.h"

#include <filesystem>

namespace ekf_dqn_safety {

PersonClassifier::PersonClassifier(ModelInfo info) : info_(std::move(info)) {
  if (!std::filesystem::is_regular_file(info_.onnx_path))
    throw ModelError("model file " + info_.onnx_path + " does not exist");
  try {
    net_ = cv::dnn::readNetFromONNX(info_.onnx_path);
  } catch (const cv::Exception& e) {
    throw ModelError("model file " + info_.onnx_path + " cannot be read as ONNX: " + e.what());
  }
  if (net_.empty()) throw ModelError("model file " + info_.onnx_path + " holds no network");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  const int sizes[] = {1, 4, info_.height, info_.width};
  cv::Mat blank(4, sizes, CV_32F, cv::Scalar(0));
  cv::Mat out;
  try {
    out = probabilities(blank);
  } catch (const cv::Exception& e) {
    throw ModelError("model " + info_.onnx_path + " does not take a 1x4x" +
                     std::to_string(info_.height) + "x" + std::to_string(info_.width) +
                     " input: " + e.what());
  }
  if (out.total() != 2)
    throw ModelError("model " + info_.onnx_path + " gives " + std::to_string(out.total()) +
                     " outputs per frame (want 2: not near, near)");
}

cv::Mat PersonClassifier::probabilities(const cv::Mat& blob) {
  net_.setInput(blob);
  return net_.forward().clone();
}

float PersonClassifier::pNear(const cv::Mat& blob) {
  const cv::Mat p = probabilities(blob);
  return p.ptr<float>()[1];
}

}  // namespace ekf_dqn_safety
