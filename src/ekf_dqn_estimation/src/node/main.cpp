#include <exception>

#include <ros/ros.h>

#include "ekf_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "ekf_node");
  // Outside the try: the last NodeHandle going out of scope shuts rosconsole down, and
  // the error below must still be printed.
  ros::NodeHandle nh, pnh("~");
  try {
    ekf_dqn_estimation::EkfNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    // A bad parameter: say which and exit non-zero, without a core dump.
    ROS_FATAL("ekf_node: %s", e.what());
    return 1;
  }
  return 0;
}
