// One RGB-D frame to the network's input blob, exactly as training/preprocess.py does it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "ekf_dqn_safety/model_info.h"

namespace ekf_dqn_safety {

// A frame as the camera driver delivers it: rgb8 and 32FC1 metres (NaN = no reading).
struct FrameView {
  int width = 0, height = 0;
  std::string rgb_encoding, depth_encoding;
  const std::uint8_t* rgb = nullptr;
  std::size_t rgb_step = 0;  // bytes per row
  const float* depth = nullptr;
  std::size_t depth_step = 0;  // bytes per row
};

// The problem of a frame whose depth image has no valid pixel: readable, but the camera
// measured nothing (on the track: something nearer than its minimum range fills the view).
extern const char kBlankDepth[];

// Why a frame cannot be classified (wrong size or encoding, no valid depth at all), or
// nothing when it can.
std::optional<std::string> frameProblem(const FrameView& f, const ModelInfo& m);
// The same checks for a backend that takes frames of any size (the box detectors): only
// the encodings, the data's extent and some valid depth.
std::optional<std::string> frameProblem(const FrameView& f);

// NCHW float blob 1 x 4 x H x W. The frame must have passed frameProblem().
cv::Mat makeBlob(const FrameView& f, const ModelInfo& m);

}  // namespace ekf_dqn_safety
