// The first safety model (person_near: "a person within near_distance in view") as a
// PersonLocator: when it fires, the nearest valid depth at or above the horizon is taken
// as the person, at its column. It knows no more than that one person is near somewhere
// in view; the per-column network (ColumnLocator) replaces it for simulated people.
#pragma once

#include <memory>

#include "ekf_dqn_safety/classifier.h"
#include "ekf_dqn_safety/person_locator.h"

namespace ekf_dqn_safety {

class NearLocator : public PersonLocator {
 public:
  NearLocator(ModelInfo info, CameraGeometry camera, double threshold, double horizon_row);
  std::vector<PersonPoint> locate(const FrameView& frame) override;
  std::string name() const override;
  // The classifier's p(person near) of the last frame, whether or not it fired.
  float frameScore(const std::vector<PersonPoint>&) const override { return last_p_; }

 private:
  PersonClassifier classifier_;
  CameraGeometry camera_;
  double threshold_;
  double horizon_row_;  // rows at or above it hold no floor
  float last_p_ = 0.0f;
};

}  // namespace ekf_dqn_safety
