// Precision and recall of the box detectors on the hand-annotated frames, as a Markdown
// table; with --card also into its block of models/MODEL_CARD.md.
//   person_eval FIXTURE_YAML MODEL_DIR [--card MODEL_CARD.md] [ssd input sizes: 300 224 160 128]
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "ekf_dqn_safety/annotated_frames.h"
#include "ekf_dqn_safety/card_section.h"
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
    std::fprintf(stderr,
                 "usage: person_eval FIXTURE_YAML MODEL_DIR [--card MODEL_CARD.md] [sizes]\n");
    return 2;
  }
  std::string card;
  std::vector<int> sizes;
  for (int i = 3; i < argc; ++i) {
    if (std::string(argv[i]) == "--card" && i + 1 < argc)
      card = argv[++i];
    else
      sizes.push_back(std::atoi(argv[i]));
  }
  if (sizes.empty()) sizes = {300, 224, 160, 128};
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
    HogConfig small;  // the cheaper scan person_bench times too
    small.scan_width = 320;
    backends.push_back(std::make_unique<HogPersonLocator>(small, g));
    std::string out;
    appendf(out,
            "## Real-camera person detectors: SSD and HOG on annotated photos\n\n"
            "Written by `catkin_ws/devel/lib/ekf_dqn_safety/person_eval "
            "src/ekf_dqn_safety/test/fixtures/people_frames.yaml src/ekf_dqn_safety/models "
            "--card src/ekf_dqn_safety/models/MODEL_CARD.md` (repository root, after `make "
            "build`). "
            "%zu frames from Debian's opencv-doc and darknet packages (%d without anyone), "
            "%d people boxed by hand. A detection counts when its IoU with a still unmatched "
            "annotated box is >= 0.5 (greedy by score); every other detection is a false "
            "positive. SSD score threshold %.2f; HOG: OpenCV's default people detector, SVM "
            "threshold 0, at full resolution and scaled to 320 px wide, windows shrunk by %.0f %% "
            "/ %.0f %% of their width / "
            "height per side. The SSD threshold and the HOG insets were chosen looking at these "
            "same frames and there is no held-out set: read the figures as a sanity check on "
            "very few people, not as an accuracy estimate. The model: `ssdlite_person.md`.\n\n",
            frames.size(), empty, people, SsdConfig{}.score_threshold, 100 * HogConfig{}.inset_x,
            100 * HogConfig{}.inset_y);
    out +=
        "| backend | TP | FP | FN | precision | recall | recall, people >= 15 % of frame "
        "height |\n|---|---|---|---|---|---|---|\n";
    for (auto& b : backends) {
      const Counts c = evaluate(*b, frames);
      appendf(out, "| %s | %d | %d | %d | %.2f | %.2f | %.2f (%d of %d) |\n", b->name().c_str(),
              c.tp, c.fp, c.fn, ratio(c.tp, c.tp + c.fp), ratio(c.tp, c.tp + c.fn),
              ratio(c.tall_found, c.tall), c.tall_found, c.tall);
    }
    std::fputs(out.c_str(), stdout);
    if (!card.empty()) writeCardSection(card, "person_eval", out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "person_eval: %s\n", e.what());
    return 1;
  }
  return 0;
}
