// Where base_link can go in a world: an occupancy-grid flood fill from the start pose, for
// the world-file checks (a start outside the room, a target nobody can reach).
#pragma once

#include <cstddef>
#include <vector>

#include "ekf_dqn_sim/world_config.h"

namespace ekf_dqn_sim {

struct Reachability {
  bool start_free = false;             // the start cell is at least `clearance` from every box
  bool enclosed = false;               // the fill never reached the border: walls close the room
  std::vector<bool> target_reachable;  // per target: a reached cell lies within its radius
  std::size_t cells_reached = 0;
  // The grid the fill ran on: whether the cell of p was reached from the start.
  bool reachedAt(const Vec2& p) const;

  std::vector<char> reached;
  double x0 = 0.0, y0 = 0.0, resolution = 0.05;
  long nx = 0, ny = 0;
};

// Cells of `resolution` m over the walls' bounding box plus a margin; a cell is free when its
// centre is at least `clearance` from every wall and obstacle. With the robot's half width as
// clearance the test is a necessary condition: a world it rejects cannot be driven, a world
// it accepts may still need manoeuvres the actions cannot make (people are not obstacles
// here: they move).
Reachability reachability(const WorldConfig& w, double clearance, double resolution = 0.05);

}  // namespace ekf_dqn_sim
