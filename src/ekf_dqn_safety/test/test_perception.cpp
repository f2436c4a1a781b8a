// The safety node's backend choice (makePerception): every name a parameter can give builds
// its backend once, with the frame check that backend needs; anything else is refused.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "ekf_dqn_safety/perception.h"

using namespace ekf_dqn_safety;

namespace {

PerceptionOptions optionsFor(const std::string& backend) {
  PerceptionOptions o;
  o.backend = backend;
  o.threads = 1;
  if (backend == "near") o.model = std::string(MODEL_DIR) + "/person_near.yaml";
  if (backend == "columns") o.model = std::string(MODEL_DIR) + "/person_columns.yaml";
  o.ssd = defaultSsdConfig(MODEL_DIR);
  return o;
}

// An rgb8 + 32FC1 frame of the given size, grey with everything 2 m away.
struct Frame {
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth;
  FrameView view;
  Frame(int w, int h) : rgb(3 * w * h, 128), depth(w * h, 2.0f) {
    view.width = w;
    view.height = h;
    view.rgb_encoding = "rgb8";
    view.depth_encoding = "32FC1";
    view.rgb = rgb.data();
    view.rgb_step = 3 * w;
    view.depth = depth.data();
    view.depth_step = 4 * w;
  }
};

}  // namespace

TEST(Perception, NetworkBackendsTakeTheirTrainingSizeOnly) {
  for (const char* b : {"near", "columns"}) {
    const Perception p = makePerception(optionsFor(b));
    ASSERT_TRUE(p.input) << b;
    EXPECT_EQ(p.locator->name().rfind(b, 0), 0u) << p.locator->name();
    EXPECT_EQ(p.camera.width, p.input->width);
    EXPECT_FALSE(p.frameProblem(Frame(p.input->width, p.input->height).view)) << b;
    const auto wrong = p.frameProblem(Frame(2 * p.input->width, p.input->height).view);
    ASSERT_TRUE(wrong) << b;
    EXPECT_NE(wrong->find("the model takes"), std::string::npos) << *wrong;
  }
}

TEST(Perception, BoxDetectorsTakeAnySize) {
  for (const char* b : {"ssd", "hog"}) {
    Perception p = makePerception(optionsFor(b));
    EXPECT_FALSE(p.input) << b;
    EXPECT_EQ(p.locator->name().rfind(b, 0), 0u) << p.locator->name();
    for (int w : {80, 320, 641}) {
      Frame f(w, 3 * w / 4);
      EXPECT_FALSE(p.frameProblem(f.view)) << b << " " << w;
      // A grey frame holds nobody.
      EXPECT_TRUE(p.locator->locate(f.view).empty()) << b << " " << w;
      EXPECT_EQ(p.locator->frameScore({}), 0.0f);
    }
  }
}

TEST(Perception, NearReportsItsClassifierScoreEvenBelowTheThreshold) {
  PerceptionOptions o = optionsFor("near");
  o.threshold = 0.999999;  // nothing fires
  Perception p = makePerception(o);
  Frame f(p.input->width, p.input->height);
  EXPECT_TRUE(p.locator->locate(f.view).empty());
  const float score = p.locator->frameScore({});
  EXPECT_GT(score, 0.0f);  // a sigmoid's output, never exactly 0
  EXPECT_LT(score, 1.0f);
}

TEST(Perception, DefaultScoreIsTheHighestConfidence) {
  const Perception p = makePerception(optionsFor("hog"));
  PersonPoint a, b;
  a.confidence = 0.3;
  b.confidence = 0.8;
  EXPECT_FLOAT_EQ(p.locator->frameScore({a, b}), 0.8f);
}

TEST(Perception, UnknownBackendsAndMissingModelsAreRefusedByName) {
  try {
    makePerception(optionsFor("yolo"));
    FAIL() << "an unknown backend was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'yolo'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("near, columns, ssd or hog"), std::string::npos);
  }
  PerceptionOptions o = optionsFor("ssd");
  o.ssd.graph_path = "/nonexistent/graph.pb";
  try {
    makePerception(o);
    FAIL() << "a missing SSD graph was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/graph.pb"), std::string::npos) << e.what();
  }
  o = optionsFor("columns");
  o.model = "/nonexistent/columns.yaml";
  EXPECT_THROW(makePerception(o), ModelError);
}
