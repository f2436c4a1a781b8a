#include <gtest/gtest.h>

#include "ekf_dqn_safety/tick_gate.h"

using Gate = ekf_dqn_safety::TickGate<int>;

TEST(TickGate, WaitsForManifestAndFrame) {
  Gate g(2.0);
  g.addCommand(100, 1, 0.0);
  EXPECT_TRUE(g.release(0.1).empty());  // no manifest yet
  g.onManifest(100, true);
  EXPECT_TRUE(g.release(0.1).empty());  // the frame of the tick is due
  g.onFrameDone(100);
  const auto r = g.release(0.2);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].command, 1);
  EXPECT_FALSE(r[0].frame_missing);
  EXPECT_FALSE(r[0].manifest_missing);
}

TEST(TickGate, NoCameraInTheManifestNeedsNoFrame) {
  Gate g(2.0);
  g.onManifest(100, false);
  g.addCommand(100, 7, 0.0);
  ASSERT_EQ(g.release(0.0).size(), 1u);
}

TEST(TickGate, AnyArrivalOrderGivesTheSameRelease) {
  for (int order = 0; order < 3; ++order) {
    Gate g(2.0);
    auto step = [&](int k) {
      if (k == 0) g.onManifest(5, true);
      if (k == 1) g.onFrameDone(5);
      if (k == 2) g.addCommand(5, 3, 0.0);
    };
    for (int k = 0; k < 3; ++k) step((k + order) % 3);
    const auto r = g.release(0.0);
    ASSERT_EQ(r.size(), 1u) << "order " << order;
    EXPECT_FALSE(r[0].frame_missing);
  }
}

TEST(TickGate, MissingFrameReleasesAfterTheWait) {
  Gate g(1.0);
  g.onManifest(100, true);
  g.addCommand(100, 1, 10.0);
  EXPECT_TRUE(g.release(10.9).empty());
  const auto r = g.release(11.1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].frame_missing);
  g.onFrameDone(100);  // too late: ignored
  EXPECT_EQ(g.pending(), 0u);
}

TEST(TickGate, ReleasesInStampOrderAndDropsLateDuplicates) {
  Gate g(1.0);
  g.onManifest(200, false);
  g.addCommand(200, 2, 0.0);
  g.onManifest(100, true);
  g.addCommand(100, 1, 0.0);
  EXPECT_TRUE(g.release(0.0).empty());  // 200 waits behind 100
  g.onFrameDone(100);
  const auto r = g.release(0.0);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].command, 1);
  EXPECT_EQ(r[1].command, 2);
  EXPECT_FALSE(g.addCommand(200, 9, 0.0));
  EXPECT_FALSE(g.addCommand(150, 9, 0.0));
}

TEST(TickGate, FirstCommandOfAStampIsKept) {
  Gate h(1.0);
  EXPECT_TRUE(h.addCommand(100, 1, 0.0));
  EXPECT_FALSE(h.addCommand(100, 2, 0.0));
  h.onManifest(100, false);
  const auto r = h.release(0.0);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].command, 1);
}

TEST(TickGate, WaitsForTheSonarScanWhenItIsDue) {
  Gate g(1.0);
  g.onManifest(100, true, true);
  g.onFrameDone(100);
  g.addCommand(100, 7, 0.0);
  EXPECT_TRUE(g.release(0.1).empty());
  g.onSonarDone(100);
  const auto r = g.release(0.2);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].sonar_missing);
  // A scan that never comes: released after the wait, saying so.
  g.onManifest(200, true, true);
  g.onFrameDone(200);
  g.addCommand(200, 8, 0.0);
  const auto late = g.release(1.5);
  ASSERT_EQ(late.size(), 1u);
  EXPECT_TRUE(late[0].sonar_missing);
  EXPECT_FALSE(late[0].frame_missing);
}
