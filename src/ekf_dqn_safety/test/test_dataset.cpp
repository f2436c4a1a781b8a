#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "ekf_dqn_safety/dataset.h"

using namespace ekf_dqn_safety;

namespace {
DatasetConfig small(std::uint64_t seed) {
  DatasetConfig c;
  c.frames = 60;
  c.seed = seed;
  c.frames_per_world = 10;
  return c;
}
}  // namespace

TEST(Dataset, FrameIsAFunctionOfSeedAndIndex) {
  DatasetGenerator a(small(3)), b(small(3)), c(small(4));
  for (int i : {0, 7, 31}) {
    const auto fa = a.frame(i), fb = b.frame(i), fc = c.frame(i);
    EXPECT_EQ(fa.frame.rgb, fb.frame.rgb);
    EXPECT_EQ(fa.frame.depth.size(), fb.frame.depth.size());
    for (size_t k = 0; k < fa.frame.depth.size(); ++k)
      ASSERT_TRUE(fa.frame.depth[k] == fb.frame.depth[k] ||
                  (std::isnan(fa.frame.depth[k]) && std::isnan(fb.frame.depth[k])));
    EXPECT_NE(fa.frame.rgb, fc.frame.rgb);
  }
}

TEST(Dataset, BalancedAndLabelledFromTheRender) {
  DatasetConfig cfg = small(5);
  DatasetGenerator g(cfg);
  int near = 0;
  for (int i = 0; i < cfg.frames; ++i) {
    const auto f = g.frame(i);
    EXPECT_EQ(f.near, i % 2 == 0) << i;
    near += f.near;
    if (f.near) {
      // A near frame shows a person within near_distance, enough of them to see.
      EXPECT_GE(f.nearest_distance, cfg.min_distance - 1e-9) << i;
      EXPECT_LE(f.nearest_distance, cfg.near_distance) << i;
      EXPECT_GE(f.nearest_pixels, cfg.min_visible_fraction * cfg.camera.width * cfg.camera.height)
          << i;
    } else if (f.nearest_distance >= 0) {
      EXPECT_TRUE(f.nearest_distance > cfg.near_distance || f.scene != Scene::kNear) << i;
    }
    EXPECT_EQ(f.frame.width, cfg.camera.width);
  }
  EXPECT_EQ(near, cfg.frames / 2);
  EXPECT_EQ(g.stats().frames, cfg.frames);
}

TEST(Dataset, EveryNegativeSceneOccurs) {
  DatasetConfig cfg = small(6);
  DatasetGenerator g(cfg);
  std::set<Scene> seen;
  for (int i = 1; i < 120; i += 2) seen.insert(g.frame(i).scene);
  for (Scene s : {Scene::kFar, Scene::kEmpty, Scene::kBeside, Scene::kOccluded})
    EXPECT_TRUE(seen.count(s)) << sceneName(s);
}

TEST(Dataset, RandomRoomsDiffer) {
  const auto a = randomRoom(1), b = randomRoom(2);
  EXPECT_GE(a.boxes.size(), 5u);  // four walls and at least one obstacle
  EXPECT_NE(a.boxes[0].size_x, b.boxes[0].size_x);
}

TEST(Dataset, RejectsImpossibleConfig) {
  DatasetConfig c;
  c.near_distance = 0.2;
  EXPECT_THROW(DatasetGenerator g(c), std::invalid_argument);
  c = DatasetConfig();
  c.file_world_share = 0.5;
  EXPECT_THROW(DatasetGenerator g(c), std::invalid_argument);
}

TEST(Dataset, ColumnLabelsComeFromTheMaskAndLeaveTheFramesAlone) {
  DatasetConfig a = small(8), b = small(8);
  b.column_bins = 10;
  b.column_min_pixels = 5;
  DatasetGenerator ga(a), gb(b);
  int positive = 0;
  for (int i = 0; i < 12; ++i) {
    const auto fa = ga.frame(i), fb = gb.frame(i);
    // The bins are labels only: the frame and its other labels do not change.
    EXPECT_EQ(fa.frame.rgb, fb.frame.rgb) << i;
    EXPECT_EQ(fa.near, fb.near) << i;
    ASSERT_EQ(fa.column_person.size(), 20u);
    ASSERT_EQ(fb.column_person.size(), 10u);
    for (size_t k = 0; k < fa.column_person.size(); ++k) {
      if (fa.column_person[k]) {
        ++positive;
        EXPECT_GE(fa.column_depth[k], a.camera.min_depth) << i;
        EXPECT_LE(fa.column_depth[k], a.camera.max_depth) << i;
      } else {
        EXPECT_EQ(fa.column_depth[k], -1.0f) << i;
      }
    }
    // Coarser bins with a stricter pixel count mark no strip the finer ones left empty.
    for (size_t k = 0; k < fb.column_person.size(); ++k) {
      if (fb.column_person[k]) {
        EXPECT_TRUE(fa.column_person[2 * k] || fa.column_person[2 * k + 1]) << i;
      }
    }
    // A near person (>= 3 % of the frame, 0.3-1.2 m) in range marks at least one strip,
    // unless they stand so close that most of them is nearer than the minimum range.
    if (fa.near && fa.nearest_distance > 0.7) {
      EXPECT_GT(std::count(fa.column_person.begin(), fa.column_person.end(), 1), 0) << i;
    }
  }
  EXPECT_GT(positive, 0);
  DatasetConfig bad = small(8);
  bad.column_bins = 0;
  EXPECT_THROW(DatasetGenerator g(bad), std::invalid_argument);
}
