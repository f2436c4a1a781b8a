// People in real camera images: SSDLite MobileNetV2 (a TensorFlow Object Detection API
// graph, person class only) run by OpenCV's DNN module on the CPU. models/MODEL_CARD.md
// says where the weights come from.
#pragma once

#include <string>

#include <opencv2/dnn.hpp>

#include "ekf_dqn_safety/box_person_locator.h"

namespace ekf_dqn_safety {

struct SsdConfig {
  std::string graph_path;       // frozen graph (.pb), fetched by scripts/install_deps.sh
  std::string text_graph_path;  // OpenCV's text graph of it (.pbtxt), committed
  // The network's input; the frame is resized to it whatever its size. The graph was
  // trained at 300x300; smaller is faster, misses small (far) people first and adds a
  // spurious frame-sized box (models/ssdlite_person.md), so keep 300x300.
  int input_width = 300, input_height = 300;
  // Chosen on the annotated fixture frames (no held-out set: see models/MODEL_CARD.md):
  // their tall people score >= 0.40 at 300x300, their person-free frames <= 0.24.
  double score_threshold = 0.3;
  // OpenCV's thread pool is process-wide: cv::setNumThreads() at construction. 0 = leave it.
  int threads = 0;
};

class SsdPersonLocator : public BoxPersonLocator {
 public:
  // Loads the graph and runs it once on a blank image, so a missing or corrupt model fails
  // here, at start-up, with a ModelError naming the file.
  SsdPersonLocator(SsdConfig config, CameraGeometry camera);
  std::vector<PersonBox> detect(const cv::Mat& bgr) override;
  std::string name() const override;
  const SsdConfig& config() const { return config_; }

 private:
  SsdConfig config_;
  cv::dnn::Net net_;
};

// The config with the model files in models/ of the package (MODEL_DIR), other fields default.
SsdConfig defaultSsdConfig(const std::string& model_dir);

}  // namespace ekf_dqn_safety
