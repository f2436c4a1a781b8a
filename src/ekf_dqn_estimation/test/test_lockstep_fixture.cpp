// The shared table of arrival sequences (tests/fixtures/lockstep_arrivals.yaml), also run
// against the learner's tick assembler: both sides follow one tick rule.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "ekf_dqn_estimation/lockstep_assembler.h"

namespace ekf = ekf_dqn_estimation;

namespace {

const std::map<std::string, ekf::Input> kTopics = {{"initialpose", ekf::kInitialPose},
                                                   {"gps/fix", ekf::kGps},
                                                   {"imu/data", ekf::kImu},
                                                   {"wheel_odom", ekf::kOdom}};

std::vector<ekf::Stamp> releaseAll(ekf::LockstepAssembler& a) {
  std::vector<ekf::Stamp> out;
  while (std::optional<ekf::ReadyTick> t = a.popReady()) out.push_back(t->inputs.stamp);
  return out;
}

void apply(ekf::LockstepAssembler& a, const YAML::Node& e) {
  if (e["status"]) {
    ekf::TickInputs* s = a.slot(e["status"].as<ekf::Stamp>());
    if (s == nullptr) return;  // an already released tick
    s->has_manifest = true;
    s->episode = e["episode"].as<std::uint32_t>();
    s->episode_tick = e["tick"].as<std::uint32_t>();
    s->expected.fill(false);
    for (const YAML::Node& n : e["sensors"]) s->expected[kTopics.at(n.as<std::string>())] = true;
  } else if (e["topic"]) {
    if (ekf::TickInputs* s = a.slot(e["stamp"].as<ekf::Stamp>()))
      s->received[kTopics.at(e["topic"].as<std::string>())] = true;
  } else {
    a.addCommand(e["command"].as<ekf::Stamp>(), ekf::Command());
  }
}

}  // namespace

TEST(LockstepFixture, EveryArrivalSequenceReleasesTheTicksTheTableSays) {
  const YAML::Node table = YAML::LoadFile(LOCKSTEP_ARRIVALS);
  ASSERT_GT(table["cases"].size(), 5u);
  for (const YAML::Node& c : table["cases"]) {
    const std::string name = c["name"].as<std::string>();
    ekf::LockstepAssembler a;
    int i = 0;
    for (const YAML::Node& e : c["events"]) {
      apply(a, e);
      std::vector<ekf::Stamp> expect;
      if (e["expect"]) expect = e["expect"].as<std::vector<ekf::Stamp>>();
      EXPECT_EQ(releaseAll(a), expect) << name << ", after event " << i;
      ++i;
    }
  }
}
