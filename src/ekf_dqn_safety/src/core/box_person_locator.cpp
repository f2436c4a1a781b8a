#include "ekf_dqn_safety/box_person_locator.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace ekf_dqn_safety {

cv::Mat bgrImage(const FrameView& frame) {
  // The Mat header only borrows the driver's buffer; cvtColor makes the copy.
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb),
                    frame.rgb_step);
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

std::optional<double> boxDepth(const FrameView& frame, const cv::Rect2d& box, double central) {
  const double margin = (1.0 - central) / 2.0;
  const cv::Rect2d inner(box.x + margin * box.width, box.y + margin * box.height,
                         central * box.width, central * box.height);
  // Pixels whose centre lies inside the inner box, clipped to the frame; at least one pixel
  // so a thin box still reads the depth under its centre.
  const int u0 = std::max(0, static_cast<int>(std::floor(inner.x)));
  const int v0 = std::max(0, static_cast<int>(std::floor(inner.y)));
  const int u1 = std::min(frame.width, std::max(u0 + 1, static_cast<int>(std::ceil(inner.br().x))));
  const int v1 =
      std::min(frame.height, std::max(v0 + 1, static_cast<int>(std::ceil(inner.br().y))));
  std::vector<float> depths;
  for (int v = v0; v < v1; ++v) {
    const float* row = reinterpret_cast<const float*>(
        reinterpret_cast<const std::uint8_t*>(frame.depth) + v * frame.depth_step);
    for (int u = u0; u < u1; ++u)
      if (std::isfinite(row[u]) && row[u] > 0.0f) depths.push_back(row[u]);
  }
  if (depths.empty()) return std::nullopt;
  auto mid = depths.begin() + depths.size() / 2;
  std::nth_element(depths.begin(), mid, depths.end());
  return *mid;
}

std::vector<PersonPoint> BoxPersonLocator::locate(const FrameView& frame) {
  std::vector<PersonPoint> points;
  const CameraGeometry camera = camera_.scaledTo(frame.width);
  for (const PersonBox& b : detect(bgrImage(frame))) {
    const std::optional<double> z = boxDepth(frame, b.box);
    if (!z) continue;
    // Pixel u covers [u - 0.5, u + 0.5] in CameraGeometry's columns, so the box's centre
    // column is its centre in pixel edges minus a half.
    PersonPoint p = camera.toBase(b.box.x + b.box.width / 2.0 - 0.5, *z);
    p.confidence = b.score;
    points.push_back(p);
  }
  return points;
}

}  // namespace ekf_dqn_safety
