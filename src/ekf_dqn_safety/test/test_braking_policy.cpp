#include <gtest/gtest.h>

#include <cmath>

#include "ekf_dqn_safety/braking_policy.h"

using ekf_dqn_safety::BrakingConfig;
using ekf_dqn_safety::BrakingPolicy;

namespace {
BrakingPolicy policy(double threshold = 0.5, int clear = 2, double timeout = 1.0) {
  return BrakingPolicy(BrakingConfig{threshold, clear, timeout});
}
}  // namespace

TEST(BrakingPolicy, BrakesUntilTheFirstFrameAndReleasesOnAClearOne) {
  auto p = policy();
  EXPECT_TRUE(p.forCommand(0.0).braking);
  EXPECT_EQ(p.current().reason, "no frame yet");
  EXPECT_FALSE(p.onFrame(0.1, 0.1).braking);
  EXPECT_FALSE(p.forCommand(0.1).braking);
}

TEST(BrakingPolicy, APersonInTheFirstFrameNeedsTheFullRunOfClearFrames) {
  auto p = policy();
  EXPECT_TRUE(p.onFrame(0.0, 0.9).braking);
  EXPECT_TRUE(p.onFrame(0.1, 0.1).braking);
  EXPECT_FALSE(p.onFrame(0.2, 0.1).braking);
}

TEST(BrakingPolicy, ThresholdIsInclusive) {
  auto p = policy(0.7, 1);
  p.onFrame(0.0, 0.0);
  EXPECT_FALSE(p.onFrame(0.1, 0.69).braking);
  EXPECT_TRUE(p.onFrame(0.2, 0.7).braking);
  EXPECT_EQ(p.current().reason, "person near");
}

TEST(BrakingPolicy, ReleaseNeedsConsecutiveClearFrames) {
  auto p = policy(0.5, 3);
  for (double t : {0.0, 0.1, 0.2}) p.onFrame(t, 0.0);
  ASSERT_FALSE(p.current().braking);
  EXPECT_TRUE(p.onFrame(0.3, 0.9).braking);
  EXPECT_TRUE(p.onFrame(0.4, 0.1).braking);
  EXPECT_TRUE(p.onFrame(0.5, 0.1).braking);
  EXPECT_NE(p.current().reason.find("person near"), std::string::npos);
  EXPECT_TRUE(p.onFrame(0.6, 0.8).braking);  // the run of clear frames starts again
  EXPECT_TRUE(p.onFrame(0.7, 0.1).braking);
  EXPECT_TRUE(p.onFrame(0.8, 0.1).braking);
  EXPECT_FALSE(p.onFrame(0.9, 0.1).braking);
  EXPECT_EQ(p.current().reason, "released");
}

TEST(BrakingPolicy, BrakesWhenFramesStop) {
  auto p = policy(0.5, 1, 0.5);
  p.onFrame(1.0, 0.0);
  EXPECT_FALSE(p.forCommand(1.4).braking);
  EXPECT_FALSE(p.forCommand(1.5).braking);
  const auto d = p.forCommand(1.6);
  EXPECT_TRUE(d.braking);
  EXPECT_NE(d.reason.find("no frame for"), std::string::npos);
  // A frame again: released only after a full run of clear frames (1 here).
  EXPECT_FALSE(p.onFrame(1.7, 0.0).braking);
}

TEST(BrakingPolicy, BadAndMissingFramesBrake) {
  auto p = policy(0.5, 2);
  p.onFrame(0.0, 0.0);
  p.onFrame(0.1, 0.0);
  ASSERT_FALSE(p.current().braking);
  EXPECT_TRUE(p.onBadFrame(0.2, "no valid depth pixel").braking);
  EXPECT_EQ(p.current().reason, "bad frame: no valid depth pixel");
  p.onFrame(0.3, 0.0);
  p.onFrame(0.4, 0.0);
  ASSERT_FALSE(p.current().braking);
  EXPECT_TRUE(p.onMissingFrame(0.5).braking);
  EXPECT_TRUE(p.onFrame(0.6, std::nan("")).braking);
}

TEST(BrakingPolicy, RejectsBadConfig) {
  EXPECT_THROW(policy(0.0), std::invalid_argument);
  EXPECT_THROW(policy(1.5), std::invalid_argument);
  EXPECT_THROW(policy(0.5, 0), std::invalid_argument);
  EXPECT_THROW(policy(0.5, 1, -1.0), std::invalid_argument);
  EXPECT_THROW(policy(0.5, 1, INFINITY), std::invalid_argument);
}
