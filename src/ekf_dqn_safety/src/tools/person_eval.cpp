// Precision and recall of the box detectors on the hand-annotated frames, as the Markdown
// section of models/MODEL_CARD.md ("Real-camera person detectors").
//   person_eval FIXTURE_YAML MODEL_DIR [ssd input sizes, default 300 224 160]
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "ekf_dqn_safety/annotated_frames.h"
#include "ekf_dqn_safety/detection_metrics.h"
#include "ekf_dqn_safety/hog_person_locator.h"
#include "ekf_dqn_safety/ssd_person_locator.h"

using namespace ekf_dqn_safety;

namespace {

struct Counts {
  int tp = 0, fp = 0, fn = 0, tall = 0, tall_found = 0;
};

Counts evaluate(BoxPersonLocator& loc, const std::vector<AnnotatedFrame>& frames) {
  Counts c;
  for (const AnnotatedFrame& f : frames) {
    std::vector<cv::Rect2d> truth;
    for (const AnnotatedPerson& p : f.people) truth.push_back(p.box);
    const BoxMatching m = matchBoxes(truth, loc.detect(bgrImage(frameView(f))), 0.5);
    c.tp += m.true_positives;
    c.fp += m.false_positives;
    c.fn += m.false_negatives;
    for (std::size_t t = 0; t < truth.size(); ++t)
      if (truth[t].height >= 0.15 * f.rgb.rows) {
        ++c.tall;
        c.tall_found += m.truth_to_found[t] >= 0;
      }
  }
  return c;
}

double ratio(int a, int b) { return b > 0 ? static_cast<double>(a) / b : 0.0; }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: person_eval FIXTURE_YAML MODEL_DIR [ssd input sizes]\n");
    return 2;
  }
  std::vector<int> sizes;
  for (int i = 3; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {300, 224, 160};
  try {
    const std::vector<AnnotatedFrame> frames = loadAnnotatedFrames(argv[1]);
    int people = 0, empty = 0;
    for (const AnnotatedFrame& f : frames) {
      people += static_cast<int>(f.people.size());
      empty += f.people.empty();
    }
    // Any camera will do: precision and recall are about boxes, not points.
    const CameraGeometry g = CameraGeometry::fromFov(60.0, 640, 0.0, 0.0);
    std::vector<std::unique_ptr<BoxPersonLocator>> backends;
    for (int s : sizes) {
      SsdConfig c = defaultSsdConfig(argv[2]);
      c.input_width = c.input_height = s;
      backends.push_back(std::make_unique<SsdPersonLocator>(c, g));
    }
    backends.push_back(std::make_unique<HogPersonLocator>(HogConfig{}, g));
    std::printf(
        "%zu frames (%d without anyone), %d annotated people; a detection counts when "
        "its IoU with an unmatched annotated box is >= 0.5 (greedy by score). SSD "
        "score threshold %.2f, HOG's default SVM threshold 0.\n\n",
        frames.size(), empty, people, SsdConfig{}.score_threshold);
    std::printf(
        "| backend | TP | FP | FN | precision | recall | recall, people >= 15 %% of "
        "frame height |\n|---|---|---|---|---|---|---|\n");
    for (auto& b : backends) {
      const Counts c = evaluate(*b, frames);
      std::printf("| %s | %d | %d | %d | %.2f | %.2f | %.2f (%d of %d) |\n", b->name().c_str(),
                  c.tp, c.fp, c.fn, ratio(c.tp, c.tp + c.fp), ratio(c.tp, c.tp + c.fn),
                  ratio(c.tall_found, c.tall), c.tall_found, c.tall);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "person_eval: %s\n", e.what());
    return 1;
  }
  return 0;
}
