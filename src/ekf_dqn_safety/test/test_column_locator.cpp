// ColumnLocator without a simulator: bins to points on hand-made depth images, the YAML's
// errors, and cv::dnn against PyTorch on the committed person_columns samples.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "ekf_dqn_safety/column_locator.h"
#include "model_samples.h"

using namespace ekf_dqn_safety;

namespace {

constexpr int kW = 80, kH = 60, kBins = 20;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Image {
  std::vector<std::uint8_t> rgb = std::vector<std::uint8_t>(kW * kH * 3, 0);
  std::vector<float> depth = std::vector<float>(kW * kH, kNaN);
  void fill(int u0, int u1, int v0, int v1, float z) {
    for (int v = v0; v <= v1; ++v)
      for (int u = u0; u <= u1; ++u) depth[static_cast<size_t>(v * kW + u)] = z;
  }
  FrameView view() const {
    FrameView f;
    f.width = kW, f.height = kH;
    f.rgb_encoding = "rgb8", f.depth_encoding = "32FC1";
    f.rgb = rgb.data(), f.rgb_step = 3 * kW;
    f.depth = depth.data(), f.depth_step = sizeof(float) * kW;
    return f;
  }
};

const CameraGeometry kCam = CameraGeometry::fromFov(57.0, kW, 0.10, 0.0);

std::vector<float> bins(std::initializer_list<std::pair<int, float>> on) {
  std::vector<float> p(kBins, 0.05f);
  for (const auto& [b, v] : on) p[static_cast<size_t>(b)] = v;
  return p;
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(ColumnBins, OneRunIsOnePointAtItsCentreAndNearestDepth) {
  Image im;
  im.fill(0, kW - 1, 0, kH - 1, 4.0f);  // a wall
  im.fill(36, 43, 5, 50, 2.0f);         // a person over bins 9 and 10
  im.fill(38, 41, 10, 12, 1.9f);        // their nearest part
  const auto pts = pointsFromBins(bins({{9, 0.9f}, {10, 0.7f}}), im.view(), kCam, {}, 0.5f);
  ASSERT_EQ(pts.size(), 1u);
  const PersonPoint want = kCam.toBase(39.5, 1.9);
  EXPECT_NEAR(pts[0].x, want.x, 1e-6);
  EXPECT_NEAR(pts[0].y, want.y, 1e-6);
  EXPECT_FLOAT_EQ(static_cast<float>(pts[0].confidence), 0.9f);
}

TEST(ColumnBins, TheFloorBelowTheHorizonNeverRanges) {
  Image im;
  im.fill(0, kW - 1, 0, 29, 3.0f);
  im.fill(0, kW - 1, 30, kH - 1, 0.8f);  // floor rows, nearer than the person
  const auto pts = pointsFromBins(bins({{4, 0.8f}}), im.view(), kCam, {}, 0.5f);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_NEAR(pts[0].x, 0.10 + 3.0, 1e-6);
}

TEST(ColumnBins, ADepthJumpSplitsARunAndGapsSeparateRuns) {
  Image im;
  im.fill(0, kW - 1, 0, kH - 1, 4.2f);
  im.fill(20, 27, 0, 40, 1.0f);  // bins 5-6
  im.fill(28, 35, 0, 40, 2.5f);  // bins 7-8: touching, 1.5 m behind
  im.fill(60, 63, 0, 40, 3.0f);  // bin 15
  const auto p = bins({{5, 0.9f}, {6, 0.9f}, {7, 0.6f}, {8, 0.6f}, {15, 0.55f}});
  const auto pts = pointsFromBins(p, im.view(), kCam, {}, 0.5f);
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_NEAR(pts[0].x, 1.10, 1e-6);
  EXPECT_NEAR(pts[1].x, 2.60, 1e-6);
  EXPECT_NEAR(pts[2].x, 3.10, 1e-6);
  // Left to right in the image: decreasing bearing.
  auto bearing = [](const PersonPoint& q) { return std::atan2(q.y, q.x - 0.10); };
  EXPECT_NEAR(bearing(pts[0]), kCam.bearing(23.5), 1e-9);
  EXPECT_NEAR(bearing(pts[1]), kCam.bearing(31.5), 1e-9);
  EXPECT_GT(pts[1].y, 0.0);
  EXPECT_LT(pts[2].y, 0.0);
  // Within the jump limit it stays one person.
  ColumnLocatorOptions loose;
  loose.depth_jump = 2.0;
  EXPECT_EQ(pointsFromBins(p, im.view(), kCam, loose, 0.5f).size(), 2u);
}

TEST(ColumnBins, ANarrowFartherEdgeOfARunIsBackgroundANarrowNearerOneAPerson) {
  Image im;
  im.fill(0, kW - 1, 0, kH - 1, 4.0f);  // the wall the network's strips spill onto
  im.fill(20, 35, 0, 45, 1.5f);         // a person over bins 5-8
  im.fill(44, 47, 0, 45, 2.6f);         // another over bin 11 only
  // Bins 4 and 9-10 show only the wall beside the first person; bin 12 the wall again.
  const auto p = bins({{4, 0.8f},
                       {5, 0.9f},
                       {6, 1.0f},
                       {7, 1.0f},
                       {8, 0.9f},
                       {9, 0.7f},
                       {10, 0.6f},
                       {11, 0.9f},
                       {12, 0.6f}});
  const auto pts = pointsFromBins(p, im.view(), kCam, {}, 0.5f);
  // Bins 9-10 are two bins wide: with edge_bins 1 they stay a (wall) point of their own.
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_NEAR(pts[0].x, 1.60, 1e-6);
  EXPECT_NEAR(kCam.bearing(27.5), std::atan2(pts[0].y, pts[0].x - 0.10), 1e-9);  // bins 5-8
  EXPECT_NEAR(pts[1].x, 4.10, 1e-6);
  EXPECT_NEAR(pts[2].x, 2.70, 1e-6);
  ColumnLocatorOptions wider;
  wider.edge_bins = 2;
  const auto two = pointsFromBins(p, im.view(), kCam, wider, 0.5f);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(two[1].x, 2.70, 1e-6);
  // A narrow part nearer than its neighbours is never dropped (it may be a person in front);
  // the wall strips on either side of it are.
  Image front;
  front.fill(0, kW - 1, 0, kH - 1, 3.0f);
  front.fill(24, 27, 0, 45, 1.0f);  // bin 6 only
  const auto near =
      pointsFromBins(bins({{5, 0.9f}, {6, 0.9f}, {7, 0.9f}}), front.view(), kCam, {}, 0.5f);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_NEAR(near[0].x, 1.10, 1e-6);
}

TEST(ColumnBins, NothingAboveThresholdOrNoReadingGivesNoPoint) {
  Image im;
  im.fill(0, kW - 1, 0, kH - 1, 2.0f);
  EXPECT_TRUE(pointsFromBins(bins({{3, 0.49f}}), im.view(), kCam, {}, 0.5f).empty());
  Image blind;  // readings only on the floor
  blind.fill(0, kW - 1, 31, kH - 1, 1.0f);
  EXPECT_TRUE(pointsFromBins(bins({{3, 0.99f}}), blind.view(), kCam, {}, 0.5f).empty());
}

TEST(ColumnBins, RangeOffsetMovesThePointAlongTheAxis) {
  Image im;
  im.fill(0, kW - 1, 0, kH - 1, 2.0f);
  ColumnLocatorOptions o;
  o.range_offset = 0.2;
  const auto pts = pointsFromBins(bins({{10, 0.9f}}), im.view(), kCam, o, 0.5f);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_NEAR(pts[0].x, 2.30, 1e-6);
}

TEST(ColumnModelInfo, MissingOrWrongKeysNameTheFileAndKey) {
  const std::string base =
      "onnx: m.onnx\ninput_width: 80\ninput_height: 60\ndepth_clip: 4.5\nnear_distance: 1.2\n"
      "arch: x\npretrained: false\nmean: [0, 0, 0, 0]\nstd: [1, 1, 1, 1]\n";
  auto says = [](const std::string& path, const std::string& text) {
    try {
      loadColumnModelInfo(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  says(writeTemp("nobins.yaml", base + "threshold: 0.5\n"), "bins is missing");
  says(writeTemp("nothr.yaml", base + "bins: 20\n"), "threshold is missing");
  says(writeTemp("badbins.yaml", base + "bins: 200\nthreshold: 0.5\n"), "bins must be");
  says(writeTemp("typebins.yaml", base + "bins: many\nthreshold: 0.5\n"), "wrong type");
  says(writeTemp("badthr.yaml", base + "bins: 20\nthreshold: 1.5\n"), "threshold must be");
  EXPECT_EQ(
      loadColumnModelInfo(writeTemp("ok_cols.yaml", base + "bins: 20\nthreshold: 0.4\n")).bins, 20);
}

TEST(ColumnLocator, BadModelPathsThrowModelError) {
  EXPECT_THROW(ColumnLocator("/nonexistent/person_columns.yaml", kCam), ModelError);
  // A classifier is not a column model: person_near.yaml has no bins.
  EXPECT_THROW(ColumnLocator(MODEL_DIR "/person_near.yaml", kCam), ModelError);
  const std::string missing_onnx =
      writeTemp("gone.yaml",
                "onnx: /nonexistent/gone.onnx\ninput_width: 80\ninput_height: 60\ndepth_clip: 4.5\n"
                "near_distance: 1.2\narch: x\npretrained: false\nmean: [0, 0, 0, 0]\n"
                "std: [1, 1, 1, 1]\nbins: 20\nthreshold: 0.5\n");
  try {
    ColumnLocator l(missing_onnx, kCam);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  // The classifier's graph has 2 outputs, not one per bin.
  const std::string wrong_width = writeTemp(
      "wrong_width.yaml", "onnx: " MODEL_DIR
                          "/person_near.onnx\ninput_width: 80\ninput_height: 60\n"
                          "depth_clip: 4.5\nnear_distance: 1.2\narch: x\npretrained: false\n"
                          "mean: [0, 0, 0, 0]\nstd: [1, 1, 1, 1]\nbins: 20\nthreshold: 0.5\n");
  try {
    ColumnLocator l(wrong_width, kCam);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("gives 2 outputs"), std::string::npos) << e.what();
  }
}

TEST(ColumnLocator, OpenCvMatchesPyTorchOnTheCommittedSamples) {
  ColumnLocator l(MODEL_DIR "/person_columns.yaml", kCam);
  EXPECT_EQ(l.name(), "columns:person_columns.onnx");
  const ModelSamples s(MODEL_DIR, "person_columns_samples");
  const auto ref = s.yaml["p_torch"].as<std::vector<std::vector<double>>>();
  ASSERT_EQ(static_cast<int>(ref.size()), s.frames);
  const size_t px = static_cast<size_t>(s.width) * s.height;
  for (int i = 0; i < s.frames; ++i) {
    const cv::Mat blob = makeBlob(s.view(i), l.info().model);
    // The committed input is what preprocess.py made of the same frame.
    const float* b = blob.ptr<float>();
    for (size_t k = 0; k < 4 * px; ++k)
      ASSERT_NEAR(b[k], s.input[i * 4 * px + k], 1e-5) << "frame " << i << " value " << k;
    const std::vector<float> p = l.probabilities(blob);
    ASSERT_EQ(p.size(), ref[static_cast<size_t>(i)].size());
    for (size_t k = 0; k < p.size(); ++k)
      EXPECT_NEAR(p[k], ref[static_cast<size_t>(i)][k], 1e-4) << "frame " << i << " bin " << k;
  }
}
