// The perception backend the safety node runs, chosen by name, with what each needs. The
// choice and its checks live here, without ROS, so that every backend a parameter can name
// is built and refused the same way in the node and in the unit tests.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "ekf_dqn_safety/hog_person_locator.h"
#include "ekf_dqn_safety/model_info.h"
#include "ekf_dqn_safety/person_locator.h"
#include "ekf_dqn_safety/preprocess.h"
#include "ekf_dqn_safety/ssd_person_locator.h"

namespace ekf_dqn_safety {

struct PerceptionOptions {
  // near: the person_near classifier; columns: the per-column network (both trained on
  // simulated people); ssd: the COCO person detector; hog: OpenCV's HOG people detector.
  std::string backend = "near";
  std::string model;       // near / columns: the model's .yaml
  double threshold = 0.5;  // near: p(person near) that counts as a person
  int threads = 2;         // OpenCV threads (process-wide)
  double hfov_deg = 57.0;  // the camera as mounted
  double mount_x = 0.10, mount_y = 0.0;
  SsdConfig ssd;  // ssd: graph files and score threshold
  HogConfig hog;
};

// The backends' names, for messages: "near, columns, ssd or hog".
const char* perceptionBackends();

struct Perception {
  std::unique_ptr<PersonLocator> locator;
  // A network trained at one resolution takes frames of exactly that size; the box
  // detectors take any (nothing here).
  std::optional<ModelInfo> input;
  CameraGeometry camera;  // at the input's width (box detectors: rescaled per frame)
  // Why this frame cannot be used, or nothing when it can.
  std::optional<std::string> frameProblem(const FrameView& f) const;
};

// Builds the backend, loading its model once. Throws std::invalid_argument for an unknown
// backend and ModelError for a missing or unreadable model (naming the file).
Perception makePerception(const PerceptionOptions& o);

}  // namespace ekf_dqn_safety
