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
  ASSERT_TRUE(a.addCommand(0, {0.3, 0.1}));
  r = a.popReady();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->inputs.stamp, kTick);
  EXPECT_DOUBLE_EQ(r->command.v, 0.3);
  EXPECT_DOUBLE_EQ(r->command.omega, 0.1);

  // Anything for a released tick is stale.
  EXPECT_EQ(a.slot(kTick), nullptr);
  EXPECT_FALSE(a.addCommand(0, {1.0, 1.0}));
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
