// Small worlds built in code for the core tests.
#pragma once

#include <string>

#include "ekf_dqn_sim/simulator.h"

namespace ekf_dqn_sim {
namespace test {

inline std::string worldsDir() { return EKF_DQN_WORLDS_DIR; }

// A 40 x 40 m empty room, a start at the origin facing +x and three far
// targets; extra boxes can be appended.
inline WorldConfig openWorld() {
  WorldConfig w;
  w.name = "open";
  w.source = "<test>";
  auto wall = [](const std::string& n, double x, double y, double sx, double sy) {
    BoxSpec b;
    b.name = n;
    b.center = {x, y};
    b.size_x = sx;
    b.size_y = sy;
    b.size_z = 1.0;
    return b;
  };
  w.boxes = {wall("s", 0, -20, 40, 0.2), wall("n", 0, 20, 40, 0.2), wall("w", -20, 0, 0.2, 40),
             wall("e", 20, 0, 0.2, 40)};
  const char* names[3] = {"green", "white", "black"};
  for (int i = 0; i < 3; ++i) {
    TargetSpec t;
    t.name = names[i];
    t.center = {-15.0, 15.0 - 5.0 * i};
    w.targets.push_back(t);
  }
  return w;
}

inline BoxSpec box(const std::string& n, double x, double y, double sx, double sy,
                   double sz = 1.0) {
  BoxSpec b;
  b.name = n;
  b.center = {x, y};
  b.size_x = sx;
  b.size_y = sy;
  b.size_z = sz;
  b.is_wall = false;
  return b;
}

}  // namespace test
}  // namespace ekf_dqn_sim
