// Time per frame of the real-camera box detectors (image conversion, detection and the
// box-to-point step: all of locate()) on the annotated frames, per SSD input size and for
// the HOG baseline, with 1 and 2 OpenCV threads.
//   person_bench FIXTURE_YAML MODEL_DIR [passes, default 5] [ssd sizes, default 300 224 160 128]
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "ekf_dqn_safety/annotated_frames.h"
#include "ekf_dqn_safety/hog_person_locator.h"
#include "ekf_dqn_safety/ssd_person_locator.h"

using namespace ekf_dqn_safety;

namespace {

void row(BoxPersonLocator& loc, const std::vector<AnnotatedFrame>& frames, int passes,
         int threads) {
  std::vector<double> ms;
  for (const AnnotatedFrame& f : frames) (void)loc.locate(frameView(f));  // warm-up
  for (int pass = 0; pass < passes; ++pass)
    for (const AnnotatedFrame& f : frames) {
      const FrameView v = frameView(f);
      const auto t0 = std::chrono::steady_clock::now();
      volatile std::size_t n = loc.locate(v).size();
      (void)n;
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  std::sort(ms.begin(), ms.end());
  std::printf("| %s | %d | %.1f | %.1f | %zu |\n", loc.name().c_str(), threads, ms[ms.size() / 2],
              ms[ms.size() * 95 / 100], ms.size());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: person_bench FIXTURE_YAML MODEL_DIR [passes] [ssd sizes]\n");
    return 2;
  }
  const int passes = argc > 3 ? std::atoi(argv[3]) : 5;
  std::vector<int> sizes;
  for (int i = 4; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {300, 224, 160, 128};
  try {
    const std::vector<AnnotatedFrame> frames = loadAnnotatedFrames(argv[1]);
    std::printf("| backend | threads | median ms | p95 ms | frames |\n|---|---|---|---|---|\n");
    for (int threads : {1, 2}) {
      cv::setNumThreads(threads);
      const CameraGeometry g = CameraGeometry::fromFov(60.0, 640, 0.0, 0.0);
      for (int s : sizes) {
        SsdConfig c = defaultSsdConfig(argv[2]);
        c.input_width = c.input_height = s;
        SsdPersonLocator ssd(c, g);
        row(ssd, frames, passes, threads);
      }
      HogPersonLocator hog(HogConfig{}, g);
      row(hog, frames, passes, threads);
      HogConfig small;
      small.scan_width = 320;
      HogPersonLocator hog_small(small, g);
      row(hog_small, frames, passes, threads);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "person_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
