// rosrun ekf_dqn_sim check_world FILE...: the simulator's own world-file checks (keys,
// types, sizes, overlaps, start inside the room, every target reachable) on a user's worlds,
// without starting ROS. Exit 0 when every file passes, 1 otherwise.
#include <iostream>

#include "ekf_dqn_sim/geometry.h"
#include "ekf_dqn_sim/reachability.h"
#include "ekf_dqn_sim/world_config.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: check_world WORLD.yaml...\n";
    return 2;
  }
  int status = 0;
  for (int i = 1; i < argc; ++i) {
    try {
      const ekf_dqn_sim::WorldConfig w = ekf_dqn_sim::loadWorldFile(argv[i]);
      const ekf_dqn_sim::Reachability r =
          ekf_dqn_sim::reachability(w, 0.5 * ekf_dqn_sim::RobotFootprint().width);
      std::cout << argv[i] << ": ok, " << w.targets.size() << " target(s) reachable from the "
                << "start, " << r.cells_reached * 0.05 * 0.05 << " m^2 drivable\n";
    } catch (const ekf_dqn_sim::WorldFileError& e) {
      std::cerr << e.what() << "\n";
      status = 1;
    }
  }
  return status;
}
