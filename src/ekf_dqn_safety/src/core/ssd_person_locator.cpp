#include "ekf_dqn_safety/ssd_person_locator.h"

#include <filesystem>

#include <opencv2/core/utility.hpp>

namespace ekf_dqn_safety {

namespace {

void requireFile(const std::string& path, const char* what) {
  if (!std::filesystem::is_regular_file(path))
    throw ModelError(std::string(what) + " " + path +
                     " does not exist (scripts/install_deps.sh fetches the SSD graph)");
}

}  // namespace

SsdConfig defaultSsdConfig(const std::string& model_dir) {
  SsdConfig c;
  c.graph_path = model_dir + "/ssdlite_person/frozen_inference_graph.pb";
  c.text_graph_path = model_dir + "/ssdlite_person.pbtxt";
  return c;
}

SsdPersonLocator::SsdPersonLocator(SsdConfig config, CameraGeometry camera)
    : BoxPersonLocator(camera), config_(std::move(config)) {
  requireFile(config_.graph_path, "SSD graph");
  requireFile(config_.text_graph_path, "SSD text graph");
  if (config_.input_width <= 0 || config_.input_height <= 0)
    throw ModelError("SSD input size " + std::to_string(config_.input_width) + "x" +
                     std::to_string(config_.input_height) + " is empty");
  try {
    net_ = cv::dnn::readNetFromTensorflow(config_.graph_path, config_.text_graph_path);
  } catch (const cv::Exception& e) {
    throw ModelError("SSD graph " + config_.graph_path + " with text graph " +
                     config_.text_graph_path + " cannot be read: " + e.what());
  }
  if (net_.empty()) throw ModelError("SSD graph " + config_.graph_path + " holds no network");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  if (config_.threads > 0) cv::setNumThreads(config_.threads);
  try {
    detect(cv::Mat(config_.input_height, config_.input_width, CV_8UC3, cv::Scalar::all(0)));
  } catch (const cv::Exception& e) {
    throw ModelError("SSD graph " + config_.graph_path + " does not run at " +
                     std::to_string(config_.input_width) + "x" +
                     std::to_string(config_.input_height) + ": " + e.what());
  }
}

std::vector<PersonBox> SsdPersonLocator::detect(const cv::Mat& bgr) {
  // The graph keeps TF's own preprocessing (x / 127.5 - 1), so the blob is raw 0..255 RGB.
  net_.setInput(cv::dnn::blobFromImage(bgr, 1.0,
                                       cv::Size(config_.input_width, config_.input_height),
                                       cv::Scalar(), /*swapRB=*/true, /*crop=*/false));
  const cv::Mat out = net_.forward();
  // DetectionOutput: 1 x 1 x N x 7 rows of (image, class, score, x0, y0, x1, y1), the
  // corners as fractions of the input, so of the frame too (the resize keeps fractions).
  const cv::Mat rows(out.size[2], out.size[3], CV_32F, const_cast<float*>(out.ptr<float>()));
  const cv::Rect2d frame(0, 0, bgr.cols, bgr.rows);
  std::vector<PersonBox> boxes;
  for (int i = 0; i < rows.rows; ++i) {
    const float* r = rows.ptr<float>(i);
    if (r[1] != 1.0f || r[2] < config_.score_threshold) continue;  // class 1 is person
    const cv::Rect2d box(cv::Point2d(r[3] * bgr.cols, r[4] * bgr.rows),
                         cv::Point2d(r[5] * bgr.cols, r[6] * bgr.rows));
    const cv::Rect2d clipped = box & frame;
    if (clipped.area() > 0) boxes.push_back({clipped, r[2]});
  }
  return boxes;
}

std::string SsdPersonLocator::name() const {
  return "ssd:" + std::filesystem::path(config_.graph_path).parent_path().filename().string() +
         "@" + std::to_string(config_.input_width) + "x" + std::to_string(config_.input_height);
}

}  // namespace ekf_dqn_safety
