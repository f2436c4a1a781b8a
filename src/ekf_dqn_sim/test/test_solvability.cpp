// The paper's three actions must be enough to finish the default track: a
// waypoint controller that only ever picks (3,3), (1.5,1) or (1,1.5) rad/s.
#include <gtest/gtest.h>

#include <cstdio>

#include "ekf_dqn_sim/scripted_policy.h"
#include "ekf_dqn_sim/simulator.h"
#include "test_helpers.h"

using namespace ekf_dqn_sim;

namespace {
struct Outcome {
  MissionState mission;
  double score = 0;  // Eq. 10 summed over the episode
};

Outcome drive(const std::string& world, uint64_t seed, bool randomize) {
  Simulator sim(loadWorldFile(test::worldsDir() + "/" + world), SimConfig{});
  sim.reset(seed, randomize);
  Outcome o;
  while (!sim.output().mission.done) {
    const auto& m = sim.output().mission;
    const Vec2 goal = sim.world().targets[m.next_target].center;
    sim.step(paperActions()[scriptedAction(sim.output().truth, goal)]);
    const auto& n = sim.output().mission;
    o.score +=
        n.progress + (n.target_reached ? 1.0 : 0.0) - (n.collided || n.hit_person ? 1.0 : 0.0);
  }
  o.mission = sim.output().mission;
  return o;
}
}  // namespace

TEST(Solvability, ThreeActionsCompleteTheTrackFromTheDefaultStart) {
  const Outcome o = drive("track.yaml", 0, false);
  std::printf("track.yaml: %s after %u ticks, score %.2f\n", o.mission.reason.c_str(),
              o.mission.tick, o.score);
  EXPECT_EQ(o.mission.termination, Termination::kSuccess) << o.mission.reason;
  EXPECT_EQ(o.mission.targets_reached, 3);
  EXPECT_GE(o.mission.tick, 250u);
  EXPECT_LE(o.mission.tick, 450u);
  EXPECT_NEAR(o.score, 12.0, 1.0);
}

TEST(Solvability, RandomisedStartsAreSolvableToo) {
  int ok = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed)
    ok += drive("track.yaml", seed, true).mission.termination == Termination::kSuccess;
  EXPECT_EQ(ok, 10);
}
