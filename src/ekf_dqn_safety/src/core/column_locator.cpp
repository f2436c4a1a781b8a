#include "ekf_dqn_safety/column_locator.h"

#include <yaml-cpp/yaml.h>

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace ekf_dqn_safety {

ColumnModelInfo loadColumnModelInfo(const std::string& yaml_path) {
  ColumnModelInfo c;
  c.model = loadModelInfo(yaml_path);  // the shared keys, with their own errors
  const YAML::Node root = YAML::LoadFile(yaml_path);
  auto fail = [&](const std::string& key, const std::string& why) {
    return ModelError("model description " + yaml_path + ": " + key + " " + why);
  };
  for (const char* key : {"bins", "threshold"})
    if (!root[key]) throw fail(key, "is missing (not a column model?)");
  try {
    c.bins = root["bins"].as<int>();
    c.threshold = root["threshold"].as<float>();
  } catch (const YAML::Exception& e) {
    throw ModelError("model description " + yaml_path + ": bins or threshold has the wrong type (" +
                     e.what() + ")");
  }
  if (c.bins < 1 || c.bins > c.model.width) throw fail("bins", "must be in [1, input_width]");
  if (!(c.threshold > 0 && c.threshold < 1)) throw fail("threshold", "must be in (0, 1)");
  return c;
}

namespace {

// Bin b holds the columns u with u * bins / width == b, the split make_dataset labels with.
int firstColumn(int b, int bins, int width) { return (b * width + bins - 1) / bins; }

struct Segment {
  int first = 0, last = 0;  // bins
  float depth = std::numeric_limits<float>::infinity();
  float p = 0.0f;
};

}  // namespace

std::vector<PersonPoint> pointsFromBins(const std::vector<float>& p, const FrameView& frame,
                                        const CameraGeometry& camera,
                                        const ColumnLocatorOptions& options, float threshold) {
  const int bins = static_cast<int>(p.size()), w = frame.width;
  const double horizon = options.horizon_row < 0 ? (frame.height - 1) / 2.0 : options.horizon_row;
  constexpr float kNone = std::numeric_limits<float>::infinity();
  // Only rows at or above the horizon: below it the floor would range every bin.
  std::vector<float> nearest(static_cast<size_t>(bins), kNone);
  for (int v = 0; v < frame.height && v <= horizon; ++v) {
    const auto* row =
        reinterpret_cast<const float*>(reinterpret_cast<const std::uint8_t*>(frame.depth) +
                                       static_cast<size_t>(v) * frame.depth_step);
    for (int u = 0; u < w; ++u) {
      const float z = row[u];
      float& n = nearest[static_cast<size_t>(u * bins / w)];
      if (std::isfinite(z) && z > 0 && z < n) n = z;
    }
  }

  // Runs of bins at or above the threshold, each cut into parts where the range jumps.
  std::vector<std::vector<Segment>> runs;
  bool open = false;
  float last_depth = kNone;  // of the open part's most recent bin that had a reading
  for (int b = 0; b < bins; ++b) {
    const size_t k = static_cast<size_t>(b);
    if (!(p[k] >= threshold)) {
      open = false;
      continue;
    }
    const float z = nearest[k];
    if (!open) runs.emplace_back();
    const bool jump =
        open && z != kNone && last_depth != kNone && std::abs(z - last_depth) > options.depth_jump;
    if (!open || jump) {
      runs.back().push_back({b, b, kNone, 0.0f});
      last_depth = kNone;
      open = true;
    }
    Segment& s = runs.back().back();
    s.last = b;
    s.depth = std::min(s.depth, z);
    s.p = std::max(s.p, p[k]);
    if (z != kNone) last_depth = z;
  }

  // The network's strips spill over a person's edges onto what is behind them: a narrow part
  // farther than every neighbouring part of its run is that background, not another person.
  // Nearer parts are always kept, so this can only ever drop the farther of two readings.
  std::vector<Segment> segments;
  for (const auto& run : runs)
    for (size_t i = 0; i < run.size(); ++i) {
      const Segment& s = run[i];
      const bool narrow = s.last - s.first + 1 <= options.edge_bins;
      const bool behind_left = i == 0 || run[i - 1].depth < s.depth;
      const bool behind_right = i + 1 == run.size() || run[i + 1].depth < s.depth;
      if (run.size() > 1 && narrow && behind_left && behind_right) continue;
      segments.push_back(s);
    }

  std::vector<PersonPoint> out;
  for (const Segment& s : segments) {
    // No reading above the horizon: nearer than min range or beyond max range, so no place to
    // put the point; the labels never call such a person present either.
    if (s.depth == kNone) continue;
    const double u0 = firstColumn(s.first, bins, w);
    const double u1 = firstColumn(s.last + 1, bins, w) - 1;
    PersonPoint pt = camera.toBase((u0 + u1) / 2.0, s.depth + options.range_offset);
    pt.confidence = s.p;
    out.push_back(pt);
  }
  return out;
}

ColumnLocator::ColumnLocator(const std::string& model_yaml, CameraGeometry camera,
                             ColumnLocatorOptions options)
    : info_(loadColumnModelInfo(model_yaml)), camera_(camera), options_(options) {
  threshold_ = options_.threshold < 0 ? info_.threshold : static_cast<float>(options_.threshold);
  const std::string& onnx = info_.model.onnx_path;
  if (!std::filesystem::is_regular_file(onnx))
    throw ModelError("model file " + onnx + " (named in " + model_yaml + ") does not exist");
  try {
    net_ = cv::dnn::readNetFromONNX(onnx);
  } catch (const cv::Exception& e) {
    throw ModelError("model file " + onnx + " cannot be read as ONNX: " + e.what());
  }
  if (net_.empty()) throw ModelError("model file " + onnx + " holds no network");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  if (options_.threads > 0) cv::setNumThreads(options_.threads);
  const int sizes[] = {1, 4, info_.model.height, info_.model.width};
  const cv::Mat blank(4, sizes, CV_32F, cv::Scalar(0));
  std::vector<float> p;
  try {
    p = probabilities(blank);
  } catch (const cv::Exception& e) {
    throw ModelError("model " + onnx + " does not take a 1x4x" +
                     std::to_string(info_.model.height) + "x" + std::to_string(info_.model.width) +
                     " input: " + e.what());
  }
  if (static_cast<int>(p.size()) != info_.bins)
    throw ModelError("model " + onnx + " gives " + std::to_string(p.size()) +
                     " outputs per frame, " + model_yaml +
                     " says bins: " + std::to_string(info_.bins));
}

std::vector<float> ColumnLocator::probabilities(const cv::Mat& blob) {
  net_.setInput(blob);
  const cv::Mat out = net_.forward();
  const auto* p = out.ptr<float>();
  return std::vector<float>(p, p + out.total());
}

std::vector<PersonPoint> ColumnLocator::locate(const FrameView& frame) {
  if (const auto problem = frameProblem(frame, info_.model))
    throw ModelError("column locator cannot run on this frame: " + *problem);
  return pointsFromBins(probabilities(makeBlob(frame, info_.model)), frame, camera_, options_,
                        threshold_);
}

std::string ColumnLocator::name() const {
  return "columns:" + std::filesystem::path(info_.model.onnx_path).filename().string();
}

}  // namespace ekf_dqn_safety
