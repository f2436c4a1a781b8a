// cv::dnn cost of the committed models per frame, on frames rendered by the dataset
// generator, with 1 and 2 OpenCV threads: the classifier (preprocessing + inference) and,
// when a column model is given, ColumnLocator::locate (preprocessing + inference + points).
// `make bench` runs it.
//   safety_bench MODEL_YAML SENSORS_YAML [frames] [COLUMN_MODEL_YAML]
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include "ekf_dqn_safety/classifier.h"
#include "ekf_dqn_safety/column_locator.h"
#include "ekf_dqn_safety/dataset.h"
#include "ekf_dqn_safety/dataset_io.h"

using namespace ekf_dqn_safety;

namespace {

// Median and 95th percentile of `run` over the frames, after one warm-up pass.
template <typename Run>
std::vector<double> timeFrames(const std::vector<LabelledFrame>& data, Run run) {
  std::vector<double> ms;
  for (int pass = 0; pass < 2; ++pass) {  // the first pass warms caches up
    ms.clear();
    for (const auto& f : data) {
      const FrameView v = frameView(f.frame);
      const auto t0 = std::chrono::steady_clock::now();
      run(v);
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  std::sort(ms.begin(), ms.end());
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: safety_bench MODEL_YAML SENSORS_YAML [frames] [COLUMN_MODEL_YAML]\n");
    return 2;
  }
  const int frames = argc > 3 ? std::atoi(argv[3]) : 300;
  try {
    PersonClassifier c(loadModelInfo(argv[1]));
    DatasetConfig cfg;
    cfg.frames = frames;
    cfg.seed = 77;
    cfg.camera = loadCameraConfig(argv[2]);
    DatasetGenerator gen(cfg);
    std::vector<LabelledFrame> data;
    for (int i = 0; i < frames; ++i) data.push_back(gen.frame(i));
    std::printf(
        "| model | input | threads | median ms | p95 ms | frames |\n|---|---|---|---|---|---|\n");
    std::unique_ptr<ColumnLocator> locator;
    if (argc > 4) {
      const auto g = CameraGeometry::fromFov(cfg.camera.hfov_deg, cfg.camera.width,
                                             cfg.camera.mount_x, cfg.camera.mount_y);
      ColumnLocatorOptions o;
      o.threads = 0;  // set per row below
      locator = std::make_unique<ColumnLocator>(argv[4], g, o);
    }
    // The locator refuses frames the node would (no valid depth at all) with a ModelError.
    std::vector<LabelledFrame> usable;
    for (const auto& f : data)
      if (!frameProblem(frameView(f.frame), c.info())) usable.push_back(f);
    for (int threads : {1, 2}) {
      cv::setNumThreads(threads);
      const auto ms = timeFrames(data, [&](const FrameView& v) {
        volatile float p = c.pNear(makeBlob(v, c.info()));
        (void)p;
      });
      std::printf("| %s %.1f MB | %dx%dx4 | %d | %.2f | %.2f | %zu |\n", c.info().arch.c_str(),
                  std::filesystem::file_size(c.info().onnx_path) / 1e6, c.info().width,
                  c.info().height, threads, ms[ms.size() / 2], ms[ms.size() * 95 / 100], ms.size());
    }
    if (!locator) return 0;
    for (int threads : {1, 2}) {
      cv::setNumThreads(threads);
      std::size_t points = 0;
      const auto ms =
          timeFrames(usable, [&](const FrameView& v) { points += locator->locate(v).size(); });
      std::printf("| %s %s %.1f MB (%d bins, points) | %dx%dx4 | %d | %.2f | %.2f | %zu |\n",
                  locator->name().c_str(), locator->info().model.arch.c_str(),
                  std::filesystem::file_size(locator->info().model.onnx_path) / 1e6,
                  locator->info().bins, locator->info().model.width, locator->info().model.height,
                  threads, ms[ms.size() / 2], ms[ms.size() * 95 / 100], ms.size());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "safety_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
