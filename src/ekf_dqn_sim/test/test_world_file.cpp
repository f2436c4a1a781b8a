#include <gtest/gtest.h>

#include <string>

#include "ekf_dqn_sim/reachability.h"
#include "ekf_dqn_sim/world_config.h"
#include "test_helpers.h"

using namespace ekf_dqn_sim;

namespace {
const char* kValid = R"(
name: mini
walls:
  - {name: w1, center: [0, -3], size: [10, 0.2, 1]}
  - {name: w2, center: [0, 3], size: [10, 0.2, 1]}
  - {name: w3, center: [-5, 0], size: [0.2, 6, 1]}
  - {name: w4, center: [5, 0], size: [0.2, 6, 1]}
targets:
  - {name: green, center: [2, 0], radius: 0.35, color: [0, 200, 0]}
start: {x: 0, y: 0, theta: 0}
)";

// Expects loading `text` to fail with a message naming the file and `field`.
void expectError(const std::string& text, const std::string& field) {
  try {
    loadWorldString(text, "bad.yaml");
    FAIL() << "accepted a world with a bad " << field;
  } catch (const WorldFileError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find(field), std::string::npos) << msg;
  }
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}
}  // namespace

TEST(WorldFile, ShippedWorldsLoad) {
  const WorldConfig t = loadWorldFile(test::worldsDir() + "/track.yaml");
  EXPECT_EQ(t.targets.size(), 3u);
  EXPECT_EQ(t.targets[0].name, "green");
  EXPECT_EQ(t.targets[2].name, "black");
  EXPECT_EQ(t.people.size(), 1u);
  const WorldConfig p = loadWorldFile(test::worldsDir() + "/track_people.yaml");
  EXPECT_GT(p.people.size(), 1u);
  EXPECT_EQ(p.people[1].mode, PathMode::kReverse);
}

TEST(WorldFile, ValidMiniWorld) { EXPECT_NO_THROW(loadWorldString(kValid, "mini.yaml")); }

TEST(WorldFile, MissingField) {
  expectError(replace(kValid, "radius: 0.35, color: [0, 200, 0]", "radius: 0.35"),
              "targets[0].color");
  expectError(replace(kValid, "start: {x: 0, y: 0, theta: 0}", "start: {x: 0, y: 0}"),
              "start.theta");
}

TEST(WorldFile, WrongType) {
  expectError(replace(kValid, "center: [2, 0]", "center: [two, 0]"), "targets[0].center[0]");
  expectError(replace(kValid, "size: [10, 0.2, 1]", "size: 10"), "walls[0].size");
}

TEST(WorldFile, UnknownKey) {
  expectError(replace(kValid, "name: w1,", "name: w1, colour: [1, 2, 3],"), "walls[0].colour");
  expectError(std::string(kValid) + "gravity: 9.8\n", "gravity");
}

TEST(WorldFile, TargetInsideWall) {
  expectError(replace(kValid, "center: [2, 0]", "center: [2, -2.9]"), "targets[0].center");
}

TEST(WorldFile, StartInsideWall) {
  expectError(replace(kValid, "{x: 0, y: 0, theta: 0}", "{x: 0, y: -2.95, theta: 0}"), "start");
}

TEST(WorldFile, BadValuesAndSyntax) {
  expectError(replace(kValid, "size: [10, 0.2, 1]", "size: [10, -0.2, 1]"), "walls[0].size");
  expectError(replace(kValid, "radius: 0.35", "radius: 0"), "targets[0].radius");
  expectError(std::string(kValid) + "people:\n  - {name: p, mode: walk, path: [[1, 1]]}\n",
              "people[0].mode");
  expectError("walls: [", "YAML");
}

TEST(WorldFile, SocialPeople) {
  const std::string box =
      replace(kValid, "targets:",
              "obstacles:\n  - {name: crate, center: [-2, 1.5], size: [1, 1, 1]}\n"
              "targets:");
  const std::string person =
      "people:\n  - {name: p, mode: social, speed: 1.0, route: random, wait: 2, attention: 0.5,\n"
      "     trigger_distance: 1.5, path: [[-3, -1], [3, -1], [3, 1]]}\n";
  const WorldConfig w = loadWorldString(box + person, "ok.yaml");
  ASSERT_EQ(w.people.size(), 1u);
  EXPECT_EQ(w.people[0].mode, PathMode::kSocial);
  EXPECT_EQ(w.people[0].social.route, Route::kRandom);
  EXPECT_EQ(w.people[0].social.wait, 2.0);
  EXPECT_EQ(w.people[0].social.attention, 0.5);
  EXPECT_EQ(w.people[0].social.trigger_distance, 1.5);
  // A waypoint inside the crate (or closer to it than the person's radius).
  expectError(box + replace(person, "[3, 1]", "[-2, 1.5]"), "people[0].path[2]");
  expectError(box + replace(person, "[3, 1]", "[-2.6, 1.5]"), "people[0].path[2]");
  expectError(box + replace(person, "speed: 1.0", "speed: 3.0"), "people[0].speed");
  expectError(box + replace(person, "speed: 1.0, ", ""), "people[0].speed");
  expectError(box + replace(person, "attention: 0.5", "attention: 1.5"), "people[0].attention");
  expectError(box + replace(person, "wait: 2", "wait: -1"), "people[0].wait");
  expectError(box + replace(person, "route: random", "route: zigzag"), "people[0].route");
  expectError(box + replace(person, "trigger_distance: 1.5", "trigger_distance: 1e9"),
              "people[0].trigger_distance");
  expectError(box + replace(person, "mode: social", "mode: loop"), "people[0].route");
  expectError(box + replace(person, "route: random", "phase: 1"), "people[0].phase");
  // Scripted people: a walking speed no person has, a waypoint inside a box.
  const std::string walker =
      "people:\n  - {name: q, mode: loop, speed: 0.5, path: [[-3, -1], [3, -1]]}\n";
  EXPECT_NO_THROW(loadWorldString(box + walker, "ok.yaml"));
  expectError(box + replace(walker, "speed: 0.5", "speed: 1e12"), "people[0].speed");
  expectError(box + replace(walker, "[3, -1]", "[-2, 1.5]"), "people[0].path[1]");
}

TEST(WorldFile, EveryRandomisedStartIsInTheRoomAndFree) {
  // The room is 10 x 6 m: a 50 m box (or 2.9 m around a start at the origin) leaves it.
  expectError(replace(kValid, "{x: 0, y: 0, theta: 0}", "{x: 0, y: 0, theta: 0, random_xy: 50}"),
              "start.random_xy");
  expectError(replace(kValid, "{x: 0, y: 0, theta: 0}", "{x: 0, y: 0, theta: 0, random_xy: 2.9}"),
              "start.random_xy");
  EXPECT_NO_THROW(loadWorldString(
      replace(kValid, "{x: 0, y: 0, theta: 0}", "{x: 0, y: 0, theta: 0, random_xy: 2.0}"), "ok"));
  // A box within reach of the randomised starts, and a heading range that turns the robot's
  // corner into it.
  const std::string crate = replace(kValid, "targets:",
                                    "obstacles:\n  - {name: crate, center: [0, 0.9], size: [0.4, "
                                    "0.4, 0.4]}\ntargets:");
  EXPECT_NO_THROW(loadWorldString(crate, "ok"));
  expectError(replace(crate, "{x: 0, y: 0, theta: 0}", "{x: 0, y: 0, theta: 0, random_xy: 0.6}"),
              "start.random_xy");
  // A person standing on the start (or within the randomised box) at t = 0.
  const std::string person = "people:\n  - {name: man, mode: static, path: [[0.25, 0.0]]}\n";
  expectError(std::string(kValid) + person, "people[0].path[0]");
  expectError(replace(kValid, "{x: 0, y: 0, theta: 0}", "{x: 0, y: 0, theta: 0, random_xy: 0.5}") +
                  replace(person, "[0.25, 0.0]", "[0.5, 0.5]"),
              "people[0].path[0]");
}

TEST(WorldFile, AtMostAHundredPeople) {
  std::string many = std::string(kValid) + "people:\n";
  for (int i = 0; i < 101; ++i)
    many += "  - {name: p" + std::to_string(i) + ", path: [[-4, -2]]}\n";
  expectError(many, "at most 100 people");
}

TEST(WorldFile, ValuesNoRoomNeeds) {
  expectError(
      replace(kValid, "{x: 0, y: 0, theta: 0}", "{x: 0, y: 0, theta: 0, random_theta: 1e9}"),
      "start.random_theta");
  expectError(replace(kValid, "{x: 0, y: 0, theta: 0}", "{x: 0, y: 0, theta: 7}"), "start.theta");
  expectError(replace(kValid, "name: w1,", "name: w1, yaw: 1e300,"), "walls[0].yaw");
  expectError(replace(kValid, "color: [0, 200, 0]", "color: [0, 0.5, 0]"), "targets[0].color");
  expectError(replace(kValid, "targets:\n",
                      "targets:\n  - {name: twin, center: [2, 0.1], color: [1, 2, 3]}\n"),
              "targets[1].center");
}

TEST(WorldFile, MissingFileNamesThePath) {
  try {
    loadWorldFile("/nonexistent/world.yaml");
    FAIL();
  } catch (const WorldFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/world.yaml"), std::string::npos);
  }
}

TEST(WorldFile, DuplicateKey) {
  // yaml-cpp would keep one of the two silently.
  expectError(std::string(kValid) +
                  "obstacles:\n  - name: crate\n    center: [1, 1]\n    center: [-1, 1]\n"
                  "    size: [0.5, 0.5, 0.5]\n",
              "obstacles[0].center': duplicate key");
  expectError(std::string(kValid) + "name: other\n", "'name': duplicate key");
}

TEST(WorldFile, StartOutsideTheRoom) {
  expectError(replace(kValid, "{x: 0, y: 0, theta: 0}", "{x: 7, y: 0, theta: 0}"),
              "'start': outside the room");
  // A gap in the walls: the robot could drive out of the world.
  expectError(
      replace(kValid, "center: [5, 0], size: [0.2, 6, 1]", "center: [5, 2], size: [0.2, 2, 1]"),
      "'start': outside the room, or the walls do not close it");
}

TEST(WorldFile, TargetOutsideTheRoomOrUnreachable) {
  expectError(replace(kValid, "center: [2, 0]", "center: [7, 0]"), "targets[0].center");
  // A divider wall across the room between the start and the target.
  expectError(
      std::string(kValid) + "obstacles:\n  - {name: divider, center: [1, 0], size: [0.2, 6, 1]}\n",
      "targets[0].center': target 'green' is outside the room or unreachable");
  // A gap of 0.3 m is narrower than the robot (0.381 m): still unreachable.
  expectError(std::string(kValid) +
                  "obstacles:\n  - {name: d1, center: [1, -1.6], size: [0.2, 2.8, 1]}\n"
                  "  - {name: d2, center: [1, 1.55], size: [0.2, 2.8, 1]}\n",
              "targets[0].center");
  // 1.1 m is wide enough.
  EXPECT_NO_THROW(loadWorldString(
      std::string(kValid) + "obstacles:\n  - {name: d1, center: [1, -1.75], size: [0.2, 2.5, 1]}\n"
                            "  - {name: d2, center: [1, 1.85], size: [0.2, 2.5, 1]}\n",
      "gap.yaml"));
}

TEST(WorldFile, AbsurdSizesAndCoordinates) {
  expectError(std::string(kValid) +
                  "obstacles:\n  - {name: huge, center: [1, 1], size: [1e300, 0.5, 0.5]}\n",
              "obstacles[0].size[0]': must be <= 100 m");
  expectError(replace(kValid, "center: [2, 0]", "center: [2e6, 0]"), "targets[0].center[0]");
  expectError(replace(kValid, "radius: 0.35", "radius: 1e300"), "targets[0].radius");
  expectError(replace(kValid, "{x: 0, y: 0, theta: 0}", "{x: 0, y: -1e200, theta: 0}"), "start.y");
}

TEST(Reachability, ShippedWorldsAreDrivableToEveryTarget) {
  for (const char* file : {"track.yaml", "track_people.yaml"}) {
    const WorldConfig w = loadWorldFile(test::worldsDir() + "/" + file);
    const Reachability r = reachability(w, 0.19);
    EXPECT_TRUE(r.start_free && r.enclosed) << file;
    for (size_t i = 0; i < w.targets.size(); ++i) EXPECT_TRUE(r.target_reachable[i]) << file << i;
    // The room is 9 x 8.5 m: most of it is drivable, none of the outside.
    EXPECT_GT(r.cells_reached * 0.05 * 0.05, 40.0) << file;
    EXPECT_LT(r.cells_reached * 0.05 * 0.05, 9.0 * 8.5) << file;
  }
}
