#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "ekf_dqn_safety/classifier.h"
#include "model_samples.h"

using namespace ekf_dqn_safety;

TEST(Classifier, OpenCvMatchesPyTorch) {
  PersonClassifier c(loadModelInfo(MODEL_DIR "/person_near.yaml"));
  const ModelSamples s(MODEL_DIR);
  for (int i = 0; i < s.frames; ++i) {
    const float p = c.pNear(makeBlob(s.view(i), c.info()));
    EXPECT_NEAR(p, s.p_near_torch[i], 1e-4) << "frame " << i;
    EXPECT_EQ(p >= 0.5f, s.near[i] == 1) << "frame " << i << " p " << p;
  }
}

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(Classifier, MissingUnreadableOrWrongShapeModelFailsAtStartUp) {
  ModelInfo m = loadModelInfo(MODEL_DIR "/person_near.yaml");
  ModelInfo missing = m;
  missing.onnx_path = "/nonexistent/person_near.onnx";
  try {
    PersonClassifier c(missing);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos);
  }
  ModelInfo garbage = m;
  garbage.onnx_path = writeTemp("garbage.onnx", "not a network");
  try {
    PersonClassifier c(garbage);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be read as ONNX"), std::string::npos);
  }
  ModelInfo rgb_only = m;
  rgb_only.onnx_path = FIXTURES "/three_channel.onnx";
  try {
    PersonClassifier c(rgb_only);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("does not take a 1x4x60x80 input"), std::string::npos);
  }
  ModelInfo five = m;
  five.onnx_path = FIXTURES "/five_classes.onnx";
  try {
    PersonClassifier c(five);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("gives 5 outputs"), std::string::npos);
  }
}

TEST(ModelInfo, RejectsBrokenDescriptions) {
  EXPECT_THROW(loadModelInfo("/nonexistent.yaml"), ModelError);
  EXPECT_THROW(loadModelInfo(writeTemp("bad.yaml", "onnx: [unclosed")), ModelError);
  try {
    loadModelInfo(writeTemp("short.yaml", "onnx: m.onnx\ninput_width: 80\n"));
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("input_height is missing"), std::string::npos);
  }
  const std::string good =
      "onnx: m.onnx\ninput_width: 80\ninput_height: 60\ndepth_clip: 4.5\nnear_distance: 1.2\n"
      "arch: x\npretrained: false\nmean: [0, 0, 0, 0]\n";
  EXPECT_THROW(loadModelInfo(writeTemp("std.yaml", good + "std: [1, 1, 1]\n")), ModelError);
  EXPECT_THROW(loadModelInfo(writeTemp("zero.yaml", good + "std: [1, 1, 1, 0]\n")), ModelError);
  const ModelInfo ok = loadModelInfo(writeTemp("ok.yaml", good + "std: [1, 1, 1, 1]\n"));
  EXPECT_EQ(ok.onnx_path, testing::TempDir() + "m.onnx");  // relative to the YAML's folder
}
