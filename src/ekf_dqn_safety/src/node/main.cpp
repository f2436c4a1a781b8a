#include <ros/ros.h>

#include "safety_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "safety");
  // Outlives the node object, so the fatal message below still reaches the log.
  ros::NodeHandle nh, pnh("~");
  try {
    ekf_dqn_safety::SafetyRos node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM(ros::this_node::getName() << ": " << e.what());
    return 1;
  }
  return 0;
}
