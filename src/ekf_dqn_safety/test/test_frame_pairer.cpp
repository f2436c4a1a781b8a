#include <gtest/gtest.h>

#include "ekf_dqn_safety/frame_pairer.h"

using Pairer = ekf_dqn_safety::FramePairer<int, int>;

TEST(FramePairer, PairsByExactStamp) {
  Pairer p;
  EXPECT_FALSE(p.addRgb(10, 1));
  EXPECT_FALSE(p.addRgb(20, 2));
  const auto a = p.addDepth(10, 11);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->first, 1);
  EXPECT_EQ(a->second, 11);
  const auto b = p.addDepth(20, 22);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->first, 2);
  EXPECT_EQ(p.dropped(), 0u);
}

TEST(FramePairer, DropsHalvesOlderThanAPair) {
  Pairer p;
  p.addRgb(10, 1);
  p.addDepth(5, 50);
  p.addDepth(20, 2);
  const auto pair = p.addRgb(20, 2);
  ASSERT_TRUE(pair);
  EXPECT_EQ(p.dropped(), 2u);  // rgb 10 and depth 5 will never be completed
  EXPECT_FALSE(p.addDepth(10, 1));
}

TEST(FramePairer, BoundsWhatItHolds) {
  Pairer p(3);
  for (int i = 0; i < 10; ++i) p.addRgb(i, i);
  EXPECT_EQ(p.dropped(), 7u);
  EXPECT_TRUE(p.addDepth(9, 9));
}
