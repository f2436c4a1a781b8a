// cv::dnn cost of the committed model per frame (preprocessing + inference), on frames
// rendered by the dataset generator, with 1 and 2 OpenCV threads. `make bench` runs it.
//   safety_bench MODEL_YAML SENSORS_YAML [frames]
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "ekf_dqn_safety/classifier.h"
#include "ekf_dqn_safety/dataset.h"
#include "ekf_dqn_safety/dataset_io.h"

using namespace ekf_dqn_safety;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: safety_bench MODEL_YAML SENSORS_YAML [frames]\n");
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
    for (int threads : {1, 2}) {
      cv::setNumThreads(threads);
      std::vector<double> ms;
      for (int pass = 0; pass < 2; ++pass) {  // the first pass warms caches up
        ms.clear();
        for (const auto& f : data) {
          const FrameView v = frameView(f.frame);
          const auto t0 = std::chrono::steady_clock::now();
          volatile float p = c.pNear(makeBlob(v, c.info()));
          (void)p;
          ms.push_back(
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                  .count());
        }
      }
      std::sort(ms.begin(), ms.end());
      std::printf("| %s %.1f MB | %dx%dx4 | %d | %.2f | %.2f | %zu |\n", c.info().arch.c_str(),
                  std::filesystem::file_size(c.info().onnx_path) / 1e6, c.info().width,
                  c.info().height, threads, ms[ms.size() / 2], ms[ms.size() * 95 / 100], ms.size());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "safety_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
