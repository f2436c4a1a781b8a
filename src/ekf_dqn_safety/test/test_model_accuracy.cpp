// The committed models on held-out frames generated now, with seeds and worlds training
// never saw, classified through the deployed path (makeBlob + cv::dnn). Bars of the
// safety module: accuracy >= 98 %, recall >= 99 % for people within 0.8 m.
#include <gtest/gtest.h>

#include <cstdio>

#include "ekf_dqn_safety/classifier.h"
#include "ekf_dqn_safety/dataset.h"
#include "ekf_dqn_safety/dataset_io.h"

using namespace ekf_dqn_safety;

namespace {

struct Band {
  const char* name;
  double lo, hi;
  int frames = 0, correct = 0;
};

void evaluate(DatasetConfig cfg, const char* name, const char* model) {
  PersonClassifier c(loadModelInfo(model));
  cfg.camera = loadCameraConfig(REPO_DIR "/config/sensors.yaml");
  cfg.near_distance = c.info().near_distance;
  DatasetGenerator g(cfg);
  Band bands[] = {{"0.3-0.8 m", 0, 0.8}, {"0.8-1.2 m", 0.8, 1.2}, {"1.2-2 m", 1.2, 2},
                  {"2-4 m", 2, 4},       {"4-6+ m", 4, 1e9},      {"nobody visible", -2, -0.5}};
  int classified = 0, correct = 0, close = 0, close_found = 0, refused = 0, refused_near = 0;
  for (int i = 0; i < cfg.frames; ++i) {
    const LabelledFrame f = g.frame(i);
    const FrameView v = frameView(f.frame);
    // A frame without any valid depth (a wall or box closer than the camera's minimum
    // range fills the view) never reaches the network: the node brakes on it (fail-safe).
    // It is counted apart, not as the model's answer.
    if (frameProblem(v, c.info())) {
      ++refused;
      refused_near += f.near;
      continue;
    }
    const bool predicted = c.pNear(makeBlob(v, c.info())) >= 0.5f;
    const bool ok = predicted == f.near;
    ++classified;
    correct += ok;
    if (f.near && f.nearest_distance <= 0.8) ++close, close_found += predicted;
    for (Band& b : bands) {
      const double d = f.nearest_distance;
      if (d > b.lo - (b.lo == 0 ? 1e-9 : 0) && d <= b.hi) ++b.frames, b.correct += ok;
    }
  }
  const double accuracy = double(correct) / classified;
  const double recall_close = close ? double(close_found) / close : 1.0;
  std::printf(
      "[%s] %d frames classified: accuracy %.2f %%, recall within 0.8 m %.2f %% (%d frames); "
      "%d frames without valid depth braked by the node (%d of them near)\n",
      name, classified, 100 * accuracy, 100 * recall_close, close, refused, refused_near);
  for (const Band& b : bands)
    std::printf("[%s]   %-15s %5d frames, %6.2f %% correct\n", name, b.name, b.frames,
                b.frames ? 100.0 * b.correct / b.frames : 0.0);
  EXPECT_GE(accuracy, 0.98) << name;
  EXPECT_GE(recall_close, 0.99) << name;
  EXPECT_GT(close, 100) << name;
  EXPECT_LT(refused, cfg.frames / 5) << name;
}

// Both committed classifiers: the small one is the node's default, the full one made the
// earlier results.
const char* const kFull = MODEL_DIR "/person_near.yaml";
const char* const kSmall = MODEL_DIR "/person_near_small/person_near.yaml";

}  // namespace

TEST(CommittedModel, HeldOutGeneratedRooms) {
  DatasetConfig cfg;
  cfg.frames = 1500;
  cfg.seed = 1001;  // training used seeds 1 and 2
  evaluate(cfg, "rooms, seed 1001", kFull);
  evaluate(cfg, "small model, rooms, seed 1001", kSmall);
}

TEST(CommittedModel, HeldOutTrackWorlds) {
  DatasetConfig cfg;
  cfg.frames = 600;
  cfg.seed = 1002;
  cfg.file_world_share = 1.0;
  cfg.file_worlds = {ekf_dqn_sim::loadWorldFile(REPO_DIR "/config/worlds/track.yaml"),
                     ekf_dqn_sim::loadWorldFile(REPO_DIR "/config/worlds/track_people.yaml")};
  evaluate(cfg, "track worlds, seed 1002", kFull);
  evaluate(cfg, "small model, track worlds, seed 1002", kSmall);
}
