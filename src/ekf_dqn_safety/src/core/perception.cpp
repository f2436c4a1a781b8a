#include "ekf_dqn_safety/perception.h"

#include <stdexcept>

#include "ekf_dqn_safety/column_locator.h"
#include "ekf_dqn_safety/near_locator.h"

namespace ekf_dqn_safety {
namespace {

// The box detectors' reference width: any works, CameraGeometry::scaledTo maps it to the
// width of each frame.
constexpr int kBoxReferenceWidth = 640;

}  // namespace

const char* perceptionBackends() { return "near, columns, ssd or hog"; }

std::optional<std::string> Perception::frameProblem(const FrameView& f) const {
  return input ? ekf_dqn_safety::frameProblem(f, *input) : ekf_dqn_safety::frameProblem(f);
}

Perception makePerception(const PerceptionOptions& o) {
  Perception p;
  const auto camera = [&](int width) {
    return CameraGeometry::fromFov(o.hfov_deg, width, o.mount_x, o.mount_y);
  };
  if (o.backend == "near") {
    p.input = loadModelInfo(o.model);
    p.camera = camera(p.input->width);
    p.locator =
        std::make_unique<NearLocator>(*p.input, p.camera, o.threshold, (p.input->height - 1) / 2.0);
  } else if (o.backend == "columns") {
    p.input = loadColumnModelInfo(o.model).model;
    p.camera = camera(p.input->width);
    ColumnLocatorOptions c;
    c.threads = o.threads;
    p.locator = std::make_unique<ColumnLocator>(o.model, p.camera, c);
  } else if (o.backend == "ssd") {
    p.camera = camera(kBoxReferenceWidth);
    SsdConfig c = o.ssd;
    c.threads = o.threads;
    p.locator = std::make_unique<SsdPersonLocator>(c, p.camera);
  } else if (o.backend == "hog") {
    p.camera = camera(kBoxReferenceWidth);
    p.locator = std::make_unique<HogPersonLocator>(o.hog, p.camera);
  } else {
    throw std::invalid_argument("backend '" + o.backend + "' (one of " + perceptionBackends() +
                                ")");
  }
  return p;
}

}  // namespace ekf_dqn_safety
