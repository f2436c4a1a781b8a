#include <ros/ros.h>

#include "ekf_dqn_sim/simulator_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "simulator");
  // Outlives the node object: destroying the last NodeHandle shuts roscpp and
  // its logging down, which would swallow the fatal message below.
  ros::NodeHandle nh, pnh("~");
  try {
    ekf_dqn_sim::SimulatorRos node(nh, pnh);
    // The global queue only carries roscpp's own /clock and logger services;
    // the simulator's callbacks run on its private queue inside run().
    ros::AsyncSpinner spinner(1);
    spinner.start();
    return node.run();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("simulator: " << e.what());
    return 1;
  }
}
