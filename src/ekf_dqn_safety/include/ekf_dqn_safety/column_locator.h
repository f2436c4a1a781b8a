// The column backend of PersonLocator: a network (models/person_columns.onnx) gives, per
// vertical strip ("bin") of the image, p(a person in the camera's range is seen there); the
// depth image says how far. Runs of adjacent bins at or above the threshold become person
// points; a run is split where its depth jumps, so two people side by side stay two.
#pragma once

#include <opencv2/dnn.hpp>

#include <string>
#include <vector>

#include "ekf_dqn_safety/model_info.h"
#include "ekf_dqn_safety/person_locator.h"
#include "ekf_dqn_safety/preprocess.h"

namespace ekf_dqn_safety {

// person_columns.yaml: person_near.yaml's preprocessing keys plus `bins` and `threshold`.
struct ColumnModelInfo {
  ModelInfo model;
  int bins = 0;
  float threshold = 0.5f;
};

// Throws ModelError naming the file and the key.
ColumnModelInfo loadColumnModelInfo(const std::string& yaml_path);

struct ColumnLocatorOptions {
  // OpenCV threads (cv::setNumThreads is process-wide, as for the classifier); 0 = leave.
  int threads = 2;
  // < 0: the model's threshold from the YAML.
  double threshold = -1.0;
  // Rows at or above this one are searched for a range; the floor lies only below the
  // horizon of the level camera. < 0: the optical centre, (height - 1) / 2.
  double horizon_row = -1.0;
  // Neighbouring bins whose nearest depths differ by more than this are different people.
  double depth_jump = 0.5;
  // A part of a run at most this many bins wide and farther than every neighbouring part
  // is the background beside a person (the network's strips spill over edges): dropped.
  int edge_bins = 1;
  // Added to the measured range: 0 reports the person's nearest visible surface (what a
  // separation distance needs); a body radius (~0.2 m) would report their centre.
  double range_offset = 0.0;
};

// Bins to points, without the network: what locate() does once it has p per bin.
// `p` has one probability per bin; the bins split the frame's columns evenly.
std::vector<PersonPoint> pointsFromBins(const std::vector<float>& p, const FrameView& frame,
                                        const CameraGeometry& camera,
                                        const ColumnLocatorOptions& options, float threshold);

class ColumnLocator : public PersonLocator {
 public:
  // Loads the description and the ONNX graph and runs it once on a blank frame, so a
  // missing, unreadable or wrong-shape model fails here with a ModelError saying which.
  ColumnLocator(const std::string& model_yaml, CameraGeometry camera,
                ColumnLocatorOptions options = {});
  std::vector<PersonPoint> locate(const FrameView& frame) override;
  std::string name() const override;
  // p per bin of a blob from makeBlob(), for parity checks against PyTorch.
  std::vector<float> probabilities(const cv::Mat& blob);
  const ColumnModelInfo& info() const { return info_; }
  float threshold() const { return threshold_; }

 private:
  ColumnModelInfo info_;
  CameraGeometry camera_;
  ColumnLocatorOptions options_;
  float threshold_;
  cv::dnn::Net net_;
};

}  // namespace ekf_dqn_safety
