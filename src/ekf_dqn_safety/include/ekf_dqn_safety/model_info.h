// What a classifier model expects and promises, read from the YAML file committed beside
// the ONNX graph (models/person_near.yaml). Training writes it, so the preprocessing here
// and in training/preprocess.py share one set of numbers.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

namespace ekf_dqn_safety {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModelInfo {
  std::string onnx_path;  // absolute, resolved against the YAML file's folder
  int width = 0, height = 0;
  // Channels r, g, b (pixel / 255) and depth (min(d, depth_clip) / depth_clip, missing = 0),
  // each then (x - mean) / std.
  std::array<float, 4> mean{}, std{};
  float depth_clip = 0.0f;
  double near_distance = 0.0;  // what the labels meant by "near", m
  std::string arch;
  bool pretrained = false;
};

// Throws ModelError naming the file and the key.
ModelInfo loadModelInfo(const std::string& yaml_path);

}  // namespace ekf_dqn_safety
