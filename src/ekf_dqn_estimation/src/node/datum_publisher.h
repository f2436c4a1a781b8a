// The map datum of ekf_node: fixed from the parameters, or (`datum: auto`) the first valid
// fix; published latched on ekf/datum (sensor_msgs/NavSatFix) once known.
#pragma once

#include <string>

#include <ros/ros.h>
#include <sensor_msgs/NavSatFix.h>

#include "ekf_dqn_estimation/geo_datum.h"

namespace ekf_dqn_estimation {

class DatumPublisher {
 public:
  DatumPublisher() = default;
  DatumPublisher(ros::NodeHandle& nh, const MapDatum& datum, std::string node_name,
                 std::string map_frame);

  // The datum to convert this fix with; in auto mode a valid first fix becomes it.
  const MapDatum& forFix(const sensor_msgs::NavSatFix& fix);
  const MapDatum& datum() const { return datum_; }

 private:
  void publish(const ros::Time& stamp);

  MapDatum datum_;
  std::string node_name_;
  std::string map_frame_;
  ros::Publisher pub_;
};

}  // namespace ekf_dqn_estimation
