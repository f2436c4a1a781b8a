// Reading the camera block of config/sensors.yaml and writing a dataset folder
// (rgb.u8, depth.f32, labels.csv, columns.csv, meta.yaml) that training/dataset_io.py reads.
#pragma once

#include <fstream>
#include <string>

#include "ekf_dqn_safety/dataset.h"
#include "ekf_dqn_safety/preprocess.h"

namespace ekf_dqn_safety {

// The `camera:` block of a sensors.yaml, so a dataset matches the deployed camera.
// Throws std::runtime_error naming the file and key on a bad or missing value.
ekf_dqn_sim::CameraConfig loadCameraConfig(const std::string& sensors_yaml);

// A rendered frame as the node would see it from the camera topics.
FrameView frameView(const ekf_dqn_sim::RgbdFrame& f);

class DatasetWriter {
 public:
  // Creates `dir` (and parents); throws std::runtime_error when it cannot.
  explicit DatasetWriter(const std::string& dir);
  void add(int index, const LabelledFrame& f);
  // meta.yaml, last, so a folder without it is known to be incomplete.
  void finish(const DatasetConfig& cfg, const DatasetStats& stats, const std::string& command_line);

 private:
  std::string dir_;
  std::ofstream rgb_, depth_, labels_, columns_;
  int bins_ = -1;  // from the first frame: every frame must have as many
};

}  // namespace ekf_dqn_safety
