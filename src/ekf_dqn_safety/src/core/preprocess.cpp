#include "ekf_dqn_safety/preprocess.h"

#include <cmath>

namespace ekf_dqn_safety {

const char kBlankDepth[] = "no valid depth pixel";

namespace {

std::optional<std::string> encodingProblem(const FrameView& f) {
  if (f.rgb_encoding != "rgb8") return "rgb encoding " + f.rgb_encoding + " (want rgb8)";
  if (f.depth_encoding != "32FC1") return "depth encoding " + f.depth_encoding + " (want 32FC1)";
  return std::nullopt;
}

std::optional<std::string> dataProblem(const FrameView& f) {
  if (f.width <= 0 || f.height <= 0)
    return "frame " + std::to_string(f.width) + "x" + std::to_string(f.height) + " is empty";
  if (!f.rgb || !f.depth || f.rgb_step < static_cast<std::size_t>(3 * f.width) ||
      f.depth_step < sizeof(float) * f.width)
    return std::string("image data shorter than its size says");
  for (int v = 0; v < f.height; ++v) {
    const float* row = reinterpret_cast<const float*>(
        reinterpret_cast<const std::uint8_t*>(f.depth) + v * f.depth_step);
    for (int u = 0; u < f.width; ++u)
      if (std::isfinite(row[u])) return std::nullopt;
  }
  return std::string(kBlankDepth);
}

}  // namespace

std::optional<std::string> frameProblem(const FrameView& f, const ModelInfo& m) {
  if (auto p = encodingProblem(f)) return p;
  if (f.width != m.width || f.height != m.height)
    return "frame " + std::to_string(f.width) + "x" + std::to_string(f.height) +
           " (the model takes " + std::to_string(m.width) + "x" + std::to_string(m.height) + ")";
  return dataProblem(f);
}

std::optional<std::string> frameProblem(const FrameView& f) {
  if (auto p = encodingProblem(f)) return p;
  return dataProblem(f);
}

cv::Mat makeBlob(const FrameView& f, const ModelInfo& m) {
  const int sizes[] = {1, 4, f.height, f.width};
  cv::Mat blob(4, sizes, CV_32F);
  float* out = blob.ptr<float>();
  const std::size_t plane = static_cast<std::size_t>(f.width) * f.height;
  for (int v = 0; v < f.height; ++v) {
    const std::uint8_t* rgb = f.rgb + v * f.rgb_step;
    const float* depth = reinterpret_cast<const float*>(
        reinterpret_cast<const std::uint8_t*>(f.depth) + v * f.depth_step);
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * f.width + u;
      for (int c = 0; c < 3; ++c)
        out[c * plane + i] = (rgb[3 * u + c] / 255.0f - m.mean[c]) / m.std[c];
      const float d = depth[u];
      const float x =
          std::isfinite(d) ? std::min(std::max(d, 0.0f), m.depth_clip) / m.depth_clip : 0.0f;
      out[3 * plane + i] = (x - m.mean[3]) / m.std[3];
    }
  }
  return blob;
}

}  // namespace ekf_dqn_safety
