#include <gtest/gtest.h>

#include "ekf_dqn_estimation/lockstep_assembler.h"

namespace ekf = ekf_dqn_estimation;

namespace {

constexpr ekf::Stamp kTick = 100000000;

void manifest(ekf::LockstepAssembler& a, ekf::Stamp t, std::uint32_t tick, bool gps) {
  ekf::TickInputs* s = a.slot(t);
  ASSERT_NE(s, nullptr);
  s->has_manifest = true;
  s->episode_tick = tick;
  s->expected[ekf::kGps] = gps;
  s->expected[ekf::kOdom] = true;
}

void sensor(ekf::LockstepAssembler& a, ekf::Stamp t, ekf::Input which) {
  ekf::TickInputs* s = a.slot(t);
  ASSERT_NE(s, nullptr);
  s->received[which] = true;
}

}  // namespace

TEST(LockstepAssembler, ReleasesATickOnlyWhenManifestSensorsAndCommandAreIn) {
  ekf::LockstepAssembler a;
  sensor(a, 0, ekf::kOdom);
  EXPECT_FALSE(a.popReady());  // no manifest yet
  manifest(a, 0, 0, true);
  EXPECT_FALSE(a.popReady());  // gps listed, not in
  sensor(a, 0, ekf::kGps);
  auto r = a.popReady();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->inputs.stamp, 0);
  EXPECT_EQ(r->command.v, 0.0);  // tick 0: zero command
  EXPECT_FALSE(a.popReady());

  // Tick 1 arrives, manifest first, without gps; its command (stamped t_0) comes last.
  manifest(a, kTick, 1, false);
  sensor(a, kTick, ekf::kOdom);
  EXPECT_FALSE(a.popReady());
  EXPECT_NE(a.describeWaiting().find("cmd_vel"), std::string::npos);
  ASSERT_EQ(a.addCommand(0, {0.3, 0.1}), ekf::CommandAdd::kAdded);
  r = a.popReady();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->inputs.stamp, kTick);
  EXPECT_DOUBLE_EQ(r->command.v, 0.3);
  EXPECT_DOUBLE_EQ(r->command.omega, 0.1);

  // Anything for a released tick is stale.
  EXPECT_EQ(a.slot(kTick), nullptr);
  EXPECT_EQ(a.addCommand(0, {1.0, 1.0}), ekf::CommandAdd::kStale);
}

TEST(LockstepAssembler, ReleasesInStampOrderEvenWhenALaterTickCompletesFirst) {
  ekf::LockstepAssembler a;
  manifest(a, 0, 0, false);
  sensor(a, 0, ekf::kOdom);
  ASSERT_TRUE(a.popReady());
  manifest(a, 2 * kTick, 2, false);
  sensor(a, 2 * kTick, ekf::kOdom);
  a.addCommand(kTick, {0.2, 0.0});
  manifest(a, kTick, 1, false);
  EXPECT_FALSE(a.popReady());  // tick 1 still misses odom and command
  a.addCommand(0, {0.1, 0.0});
  sensor(a, kTick, ekf::kOdom);
  auto r1 = a.popReady();
  auto r2 = a.popReady();
  ASSERT_TRUE(r1 && r2);
  EXPECT_EQ(r1->inputs.stamp, kTick);
  EXPECT_DOUBLE_EQ(r1->command.v, 0.1);
  EXPECT_EQ(r2->inputs.stamp, 2 * kTick);
  EXPECT_DOUBLE_EQ(r2->command.v, 0.2);
}

TEST(LockstepAssembler, DropsAnIncompleteFirstTickOnlyAtStartup) {
  ekf::LockstepAssembler a;
  manifest(a, 5 * kTick, 5, true);  // joined mid-tick: gps of tick 5 was missed
  sensor(a, 5 * kTick, ekf::kOdom);
  manifest(a, 6 * kTick, 6, false);
  sensor(a, 6 * kTick, ekf::kOdom);
  auto r = a.popReady();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->inputs.stamp, 6 * kTick);
  EXPECT_EQ(r->skipped_ticks, 1);
  EXPECT_TRUE(r->command_assumed);
}

TEST(LockstepAssembler, KeepsTheFirstCommandOfAStampAsTheSimulatorDoes) {
  ekf::LockstepAssembler a;
  manifest(a, 0, 0, false);
  sensor(a, 0, ekf::kOdom);
  ASSERT_TRUE(a.popReady());
  EXPECT_EQ(a.addCommand(0, {0.3, 0.1}), ekf::CommandAdd::kAdded);
  EXPECT_EQ(a.addCommand(0, {-0.5, 0.7}), ekf::CommandAdd::kDuplicate);
  EXPECT_EQ(a.duplicateCommandsTotal(), 1U);
  manifest(a, kTick, 1, false);
  sensor(a, kTick, ekf::kOdom);
  auto r = a.popReady();
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->command.v, 0.3);
  EXPECT_DOUBLE_EQ(r->command.omega, 0.1);
}

TEST(LockstepAssembler, ACompleteTickZeroSupersedesATickThatNeverCompletes) {
  // Episode 0 runs to tick 2; the learner dies after its command for tick 2 reached the
  // simulator but not the EKF, so tick 3 (manifest and sensors in) never completes. A
  // sim/reset then publishes tick 0 of episode 1: it must be released, and so must the
  // ticks after it.
  ekf::LockstepAssembler a;
  for (std::uint32_t k = 0; k < 3; ++k) {
    manifest(a, k * kTick, k, false);
    sensor(a, k * kTick, ekf::kOdom);
    if (k > 0) {
      a.addCommand((k - 1) * kTick, {0.2, 0.0});
    }
    ASSERT_TRUE(a.popReady());
  }
  manifest(a, 3 * kTick, 3, false);
  sensor(a, 3 * kTick, ekf::kOdom);
  EXPECT_FALSE(a.popReady());  // waits for the command stamped t_2
  // An incomplete later tick of episode 0 (odom missing) does not supersede anything.
  manifest(a, 4 * kTick, 4, false);
  EXPECT_FALSE(a.popReady());

  const ekf::Stamp t0 = 5 * kTick;  // tick 0 of episode 1
  ekf::TickInputs* s = a.slot(t0);
  ASSERT_NE(s, nullptr);
  s->has_manifest = true;
  s->episode = 1;
  s->episode_tick = 0;
  s->expected[ekf::kOdom] = s->expected[ekf::kInitialPose] = true;
  sensor(a, t0, ekf::kOdom);
  EXPECT_FALSE(a.popReady());  // tick 0 itself not complete yet: nothing dropped
  EXPECT_EQ(a.pendingTicks(), 3U);
  sensor(a, t0, ekf::kInitialPose);
  auto r = a.popReady();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->inputs.stamp, t0);
  EXPECT_EQ(r->inputs.episode, 1U);
  EXPECT_EQ(r->superseded, 2);
  EXPECT_EQ(r->command.v, 0.0);
  EXPECT_EQ(a.supersededTotal(), 2U);
  EXPECT_EQ(a.pendingTicks(), 0U);
  EXPECT_EQ(a.slot(3 * kTick), nullptr);  // the dropped ticks are stale now

  manifest(a, t0 + kTick, 1, false);
  sensor(a, t0 + kTick, ekf::kOdom);
  a.addCommand(t0, {0.4, 0.0});
  r = a.popReady();
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->command.v, 0.4);
  EXPECT_EQ(r->superseded, 0);
}

#include "ekf_dqn_estimation/reorder_buffer.h"

TEST(ReorderBuffer, ReleasesInStampOrderAfterTheWindow) {
  ekf::ReorderBuffer b(50);
  ekf::TimedEvent e;
  e.stamp = 100;
  e.source = ekf::kImu;
  b.push(e);
  e.stamp = 90;
  e.source = ekf::kGps;
  b.push(e);
  EXPECT_FALSE(b.pop());  // newest 100: nothing older than 50 yet
  e.stamp = 145;
  b.push(e);
  auto first = b.pop();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->stamp, 90);
  EXPECT_FALSE(b.pop());  // 100 > 145 - 50
  auto rest = b.pop(true);
  ASSERT_TRUE(rest);
  EXPECT_EQ(rest->stamp, 100);
  EXPECT_EQ(b.size(), 1U);
}
