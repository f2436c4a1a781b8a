// Time per frame of the real-camera box detectors (image conversion, detection and the
// box-to-point step: all of locate()) on the annotated frames, per SSD input size and for
// the HOG baseline, with 1 and 2 OpenCV threads; with --card also into its block of
// models/MODEL_CARD.md.
//   person_bench FIXTURE_YAML MODEL_DIR [--card MODEL_CARD.md] [passes, default 5]
//                [ssd sizes, default 300 224 160 128]
#include <ekf_dqn_common/cpu_clock.h>
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ekf_dqn_safety/annotated_frames.h"
#include "ekf_dqn_safety/card_section.h"
#include "ekf_dqn_safety/hog_person_locator.h"
#include "ekf_dqn_safety/ssd_person_locator.h"

using namespace ekf_dqn_safety;

namespace {

// CPU time of the whole process (all of OpenCV's threads), ms. On cores shared with other
// jobs the wall-clock time also counts the waits for a core; this does not.
double processCpuMs() { return 1e3 * ekf_dqn_common::processCpuSeconds(); }

void row(std::string& out, BoxPersonLocator& loc, const std::vector<AnnotatedFrame>& frames,
         int passes, int threads) {
  std::vector<double> ms, cpu_ms;
  for (const AnnotatedFrame& f : frames) (void)loc.locate(frameView(f));  // warm-up
  for (int pass = 0; pass < passes; ++pass)
    for (const AnnotatedFrame& f : frames) {
      const FrameView v = frameView(f);
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = processCpuMs();
      volatile std::size_t n = loc.locate(v).size();
      (void)n;
      cpu_ms.push_back(processCpuMs() - c0);
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  std::sort(ms.begin(), ms.end());
  const std::size_t from = out.size();
  std::sort(cpu_ms.begin(), cpu_ms.end());
  appendf(out, "| %s | %d | %.1f | %.1f | %.1f | %zu |\n", loc.name().c_str(), threads,
          ms[ms.size() / 2], ms[ms.size() * 95 / 100], cpu_ms[cpu_ms.size() / 2], ms.size());
  std::fputs(out.c_str() + from, stdout);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: person_bench FIXTURE_YAML MODEL_DIR [passes] [ssd sizes]\n");
    return 2;
  }
  std::string card;
  std::vector<int> numbers;
  for (int i = 3; i < argc; ++i) {
    if (std::string(argv[i]) == "--card" && i + 1 < argc)
      card = argv[++i];
    else
      numbers.push_back(std::atoi(argv[i]));
  }
  const int passes = numbers.empty() ? 5 : numbers.front();
  std::vector<int> sizes(numbers.size() > 1 ? numbers.begin() + 1 : numbers.end(), numbers.end());
  if (sizes.empty()) sizes = {300, 224, 160, 128};
  try {
    const std::vector<AnnotatedFrame> frames = loadAnnotatedFrames(argv[1]);
    // The figures depend on what else runs: say how busy the machine was.
    std::string load = "?";
    std::ifstream("/proc/loadavg") >> load;
    std::string out;
    appendf(out,
            "## Real-camera person detectors: time per frame\n\n"
            "Written by `catkin_ws/devel/lib/ekf_dqn_safety/person_bench "
            "src/ekf_dqn_safety/test/fixtures/people_frames.yaml src/ekf_dqn_safety/models "
            "--card src/ekf_dqn_safety/models/MODEL_CARD.md %d` (repository root). The whole "
            "`locate()` (RGB to BGR copy, detection, box-to-point) on the %zu fixture frames "
            "(280 x 286 to 868 x 600 px), %d passes after a warm-up pass, on %u cores whose "
            "1-minute load average was %s when it started (other builds and training share "
            "them). CPU ms is the process's CPU time per frame, summed over its threads: what the "
            "frame costs without the waits for a shared core.\n\n",
            passes, frames.size(), passes, std::thread::hardware_concurrency(), load.c_str());
    out +=
        "| backend | threads | median ms | p95 ms | median CPU ms | frames |\n"
        "|---|---|---|---|---|---|\n";
    std::fputs(out.c_str(), stdout);
    for (int threads : {1, 2}) {
      cv::setNumThreads(threads);
      const CameraGeometry g = CameraGeometry::fromFov(60.0, 640, 0.0, 0.0);
      for (int s : sizes) {
        SsdConfig c = defaultSsdConfig(argv[2]);
        c.input_width = c.input_height = s;
        SsdPersonLocator ssd(c, g);
        row(out, ssd, frames, passes, threads);
      }
      HogPersonLocator hog(HogConfig{}, g);
      row(out, hog, frames, passes, threads);
      HogConfig small;
      small.scan_width = 320;
      HogPersonLocator hog_small(small, g);
      row(out, hog_small, frames, passes, threads);
    }
    if (!card.empty()) writeCardSection(card, "person_bench", out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "person_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
