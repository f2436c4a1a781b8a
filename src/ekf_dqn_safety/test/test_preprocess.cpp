#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ekf_dqn_safety/model_info.h"
#include "ekf_dqn_safety/preprocess.h"
#include "model_samples.h"

using namespace ekf_dqn_safety;

TEST(Preprocess, SameBlobAsTraining) {
  const ModelInfo m = loadModelInfo(MODEL_DIR "/person_near.yaml");
  const ModelSamples s(MODEL_DIR);
  const std::size_t n = static_cast<std::size_t>(4) * s.width * s.height;
  for (int i = 0; i < s.frames; ++i) {
    const FrameView f = s.view(i);
    ASSERT_FALSE(frameProblem(f, m)) << *frameProblem(f, m);
    const cv::Mat blob = makeBlob(f, m);
    ASSERT_EQ(blob.total(), n);
    const float* got = blob.ptr<float>();
    const float* want = s.input.data() + i * n;
    double worst = 0;
    for (std::size_t k = 0; k < n; ++k) worst = std::max(worst, double(std::abs(got[k] - want[k])));
    EXPECT_LT(worst, 1e-6) << "frame " << i;
  }
}

TEST(Preprocess, NamesWhatIsWrongWithAFrame) {
  ModelInfo m;
  m.width = 4, m.height = 2, m.depth_clip = 4.5f;
  std::vector<std::uint8_t> rgb(4 * 2 * 3, 100);
  std::vector<float> depth(4 * 2, std::numeric_limits<float>::quiet_NaN());
  FrameView f{4, 2, "rgb8", "32FC1", rgb.data(), 12, depth.data(), 16};
  EXPECT_EQ(*frameProblem(f, m), "no valid depth pixel");
  depth[5] = 1.0f;
  EXPECT_FALSE(frameProblem(f, m));
  FrameView g = f;
  g.rgb_encoding = "bgr8";
  EXPECT_NE(frameProblem(g, m)->find("bgr8"), std::string::npos);
  g = f;
  g.depth_encoding = "16UC1";
  EXPECT_NE(frameProblem(g, m)->find("16UC1"), std::string::npos);
  g = f;
  g.width = 8;
  EXPECT_NE(frameProblem(g, m)->find("takes 4x2"), std::string::npos);
  g = f;
  g.rgb = nullptr;  // what the node passes when the data is shorter than the header says
  EXPECT_TRUE(frameProblem(g, m));
}

TEST(Preprocess, MissingDepthIsZeroBeforeNormalising) {
  ModelInfo m;
  m.width = 2, m.height = 1, m.depth_clip = 4.0f;
  m.mean = {0, 0, 0, 0.5f};
  m.std = {1, 1, 1, 0.25f};
  std::vector<std::uint8_t> rgb = {255, 0, 51, 0, 0, 0};
  std::vector<float> depth = {std::numeric_limits<float>::quiet_NaN(), 8.0f};
  FrameView f{2, 1, "rgb8", "32FC1", rgb.data(), 6, depth.data(), 8};
  const cv::Mat b = makeBlob(f, m);
  const float* x = b.ptr<float>();
  EXPECT_FLOAT_EQ(x[0], 1.0f);   // r of pixel 0
  EXPECT_FLOAT_EQ(x[4], 0.2f);   // b of pixel 0
  EXPECT_FLOAT_EQ(x[6], -2.0f);  // depth NaN -> 0 -> (0 - 0.5) / 0.25
  EXPECT_FLOAT_EQ(x[7], 2.0f);   // depth clipped to 4 m -> 1 -> 2
}
