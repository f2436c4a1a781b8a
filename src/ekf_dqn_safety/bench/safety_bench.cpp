// cv::dnn cost of the committed models per frame, on frames rendered by the dataset
// generator, with 1 and 2 OpenCV threads: the classifier (preprocessing + inference) and,
// when a column model is given, ColumnLocator::locate (preprocessing + inference + points).
// `make bench` runs it.
//   safety_bench MODEL_YAML SENSORS_YAML [frames] [COLUMN_MODEL_YAML]
#include <ekf_dqn_common/cpu_clock.h>
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <vector>

#include "ekf_dqn_safety/classifier.h"
#include "ekf_dqn_safety/column_locator.h"
#include "ekf_dqn_safety/dataset.h"
#include "ekf_dqn_safety/dataset_io.h"

using namespace ekf_dqn_safety;

namespace {

double cpuMs() { return 1e3 * ekf_dqn_common::processCpuSeconds(); }

struct Timing {
  std::vector<double> wall, cpu;  // ms per frame, sorted
  double median() const { return wall[wall.size() / 2]; }
  double p95() const { return wall[wall.size() * 95 / 100]; }
  double cpuMedian() const { return cpu[cpu.size() / 2]; }
};

// Wall and process-CPU ms of `run` per frame, after one warm-up pass. On a machine shared
// with other jobs the wall time includes waiting for a core; the CPU time does not (with one
// thread it is the frame's cost on an idle core; with two it is both threads' sum).
template <typename Run>
Timing timeFrames(const std::vector<LabelledFrame>& data, Run run) {
  Timing t;
  for (int pass = 0; pass < 2; ++pass) {  // the first pass warms caches up
    t.wall.clear(), t.cpu.clear();
    for (const auto& f : data) {
      const FrameView v = frameView(f.frame);
      const double c0 = cpuMs();
      const auto t0 = std::chrono::steady_clock::now();
      run(v);
      t.wall.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      t.cpu.push_back(cpuMs() - c0);
    }
  }
  std::sort(t.wall.begin(), t.wall.end());
  std::sort(t.cpu.begin(), t.cpu.end());
  return t;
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
        "| model | input | threads | median ms | p95 ms | median CPU ms | frames |\n"
        "|---|---|---|---|---|---|---|\n");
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
      std::printf("| %s %.1f MB | %dx%dx4 | %d | %.2f | %.2f | %.2f | %zu |\n",
                  c.info().arch.c_str(), std::filesystem::file_size(c.info().onnx_path) / 1e6,
                  c.info().width, c.info().height, threads, ms.median(), ms.p95(), ms.cpuMedian(),
                  ms.wall.size());
    }
    if (!locator) return 0;
    for (int threads : {1, 2}) {
      cv::setNumThreads(threads);
      const auto ms = timeFrames(usable, [&](const FrameView& v) {
        volatile std::size_t n = locator->locate(v).size();
        (void)n;
      });
      std::printf("| %s %s %.1f MB (%d bins, points) | %dx%dx4 | %d | %.2f | %.2f | %.2f | %zu |\n",
                  locator->name().c_str(), locator->info().model.arch.c_str(),
                  std::filesystem::file_size(locator->info().model.onnx_path) / 1e6,
                  locator->info().bins, locator->info().model.width, locator->info().model.height,
                  threads, ms.median(), ms.p95(), ms.cpuMedian(), ms.wall.size());
    }
    // The locator's own share: bins to points on precomputed network outputs.
    std::vector<std::vector<float>> probs;
    for (const auto& f : usable)
      probs.push_back(locator->probabilities(makeBlob(frameView(f.frame), locator->info().model)));
    std::size_t i = 0, points = 0;
    const CameraGeometry g = CameraGeometry::fromFov(cfg.camera.hfov_deg, cfg.camera.width,
                                                     cfg.camera.mount_x, cfg.camera.mount_y);
    const auto pts = timeFrames(usable, [&](const FrameView& v) {
      points += pointsFromBins(probs[i++ % probs.size()], v, g, {}, locator->threshold()).size();
    });
    std::printf("| ColumnLocator bins to points only | - | 1 | %.4f | %.4f | %.4f | %zu |\n",
                pts.median(), pts.p95(), pts.cpuMedian(), pts.wall.size());
    std::printf("\n%zu person points in %zu frames\n", points / 2, usable.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "safety_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
