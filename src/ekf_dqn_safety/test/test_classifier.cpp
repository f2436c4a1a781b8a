#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "ekf_dqn_safety/classifier.h"
#include "model_samples.h"

using namespace ekf_dqn_safety;

namespace {
// The node's own preprocessing and cv::dnn against PyTorch's output on the frames the
// training run saved beside the model.
void expectParityWithPyTorch(const std::string& dir) {
  PersonClassifier c(loadModelInfo(dir + "/person_near.yaml"));
  const ModelSamples s(dir);
  for (int i = 0; i < s.frames; ++i) {
    const float p = c.pNear(makeBlob(s.view(i), c.info()));
    EXPECT_NEAR(p, s.p_near_torch[i], 1e-4) << dir << " frame " << i;
    EXPECT_EQ(p >= 0.5f, s.near[i] == 1) << dir << " frame " << i << " p " << p;
  }
}
}  // namespace

TEST(Classifier, OpenCvMatchesPyTorch) { expectParityWithPyTorch(MODEL_DIR); }

TEST(Classifier, SmallModelOpenCvMatchesPyTorch) {
  expectParityWithPyTorch(MODEL_DIR "/person_near_small");
}

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

void expectModelError(const ModelInfo& m, const std::string& onnx, const std::string& says) {
  ModelInfo broken = m;
  broken.onnx_path = onnx;
  try {
    PersonClassifier c(broken);
    ADD_FAILURE() << onnx << " was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(Classifier, MissingUnreadableOrWrongShapeModelFailsAtStartUp) {
  const ModelInfo m = loadModelInfo(MODEL_DIR "/person_near.yaml");
  expectModelError(m, "/nonexistent/person_near.onnx", "does not exist");
  expectModelError(m, writeTemp("garbage.onnx", "not a network"), "cannot be read as ONNX");
  expectModelError(m, FIXTURES "/three_channel.onnx", "does not take a 1x4x60x80 input");
  expectModelError(m, FIXTURES "/five_classes.onnx", "gives 5 outputs");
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
