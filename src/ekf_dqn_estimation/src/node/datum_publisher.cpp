#include "datum_publisher.h"

#include <utility>

#include "ros_conversions.h"

namespace ekf_dqn_estimation {

DatumPublisher::DatumPublisher(ros::NodeHandle& nh, const MapDatum& datum, std::string node_name,
                               std::string map_frame)
    : datum_(datum), node_name_(std::move(node_name)), map_frame_(std::move(map_frame)) {
  pub_ = nh.advertise<sensor_msgs::NavSatFix>("ekf/datum", 1, true);
  if (datum_.known()) {
    publish(ros::Time(0));
  }
}

const MapDatum& DatumPublisher::forFix(const sensor_msgs::NavSatFix& fix) {
  if (!datum_.known() && fix.status.status >= sensor_msgs::NavSatStatus::STATUS_FIX &&
      datum_.adopt(fix.latitude, fix.longitude, fix.altitude)) {
    ROS_INFO("%s: datum (map origin) from the first fix: %.8f, %.8f, %.3f m", node_name_.c_str(),
             fix.latitude, fix.longitude, fix.altitude);
    publish(fix.header.stamp);
  }
  return datum_;
}

void DatumPublisher::publish(const ros::Time& stamp) {
  pub_.publish(toFix(datum_.get(), stamp, map_frame_));
}

}  // namespace ekf_dqn_estimation
