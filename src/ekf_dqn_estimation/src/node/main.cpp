#include <ros/ros.h>

#include "ekf_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "ekf_node");
  ekf_dqn_estimation::EkfNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  ros::spin();
  return 0;
}
