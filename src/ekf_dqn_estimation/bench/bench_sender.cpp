// Sender of the node benchmark (bench/node_throughput.py): publishes IMU (in a rotated
// imu_link), wheel odometry and GPS at a paced rate from C++, so the figure is the node's,
// not a Python publisher's. Prints one line: sent, received (ekf_node's diagnostics),
// seconds to send and to have everything received, median and p99 latency from a
// message's stamp (wall time at sending) to the ekf/odom it produced arriving here.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <tf2_ros/static_transform_broadcaster.h>

namespace {

std::mutex mutex;
std::map<std::string, long> received;
std::vector<double> latencies_us;

void onDiagnostics(const diagnostic_msgs::DiagnosticArrayConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex);
  for (const auto& s : msg->status) {
    for (const auto& kv : s.values) {
      if (kv.key == "received") {
        received[s.name] = std::atol(kv.value.c_str());
      }
    }
  }
}

void onOdom(const nav_msgs::OdometryConstPtr& msg) {
  const double us = (ros::Time::now() - msg->header.stamp).toSec() * 1e6;
  std::lock_guard<std::mutex> lock(mutex);
  latencies_us.push_back(us);
}

long receivedTotal() {
  std::lock_guard<std::mutex> lock(mutex);
  return received["ekf_node: gps"] + received["ekf_node: imu"] + received["ekf_node: wheel_odom"];
}

geometry_msgs::TransformStamped mount(const std::string& child, double qx, double qy, double qz,
                                      double qw, double z) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = "base_link";
  t.child_frame_id = child;
  t.transform.translation.z = z;
  t.transform.rotation.x = qx;
  t.transform.rotation.y = qy;
  t.transform.rotation.z = qz;
  t.transform.rotation.w = qw;
  return t;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "ekf_bench_sender");
  if (argc < 6) {
    std::fprintf(stderr, "usage: bench_sender RATE COUNT LAT LON ALT\n");
    return 2;
  }
  const double rate = std::atof(argv[1]);
  const long count = std::atol(argv[2]);
  ros::NodeHandle nh;
  ros::Publisher imu_pub = nh.advertise<sensor_msgs::Imu>("imu/data", 1000);
  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>("wheel_odom", 1000);
  ros::Publisher gps_pub = nh.advertise<sensor_msgs::NavSatFix>("gps/fix", 1000);
  ros::Subscriber diag = nh.subscribe("diagnostics", 10, onDiagnostics);
  ros::Subscriber odom =
      nh.subscribe("ekf/odom", 100000, onOdom, ros::TransportHints().tcpNoDelay());
  tf2_ros::StaticTransformBroadcaster static_tf;
  // A sideways IMU (roll pi/2, yaw pi/2) and an antenna above the base.
  static_tf.sendTransform(
      {mount("imu_link", 0.5, 0.5, 0.5, 0.5, 0.15), mount("gps_link", 0, 0, 0, 1, 0.5)});
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::ok() &&
         (imu_pub.getNumSubscribers() == 0 || odom_pub.getNumSubscribers() == 0 ||
          gps_pub.getNumSubscribers() == 0 || odom.getNumPublishers() == 0 || received.empty())) {
    if (ros::WallTime::now() > deadline) {
      std::fprintf(stderr, "ekf_node did not connect\n");
      return 1;
    }
    ros::WallDuration(0.05).sleep();
  }
  ros::WallDuration(1.0).sleep();  // the static transforms reach the node
  const long before = receivedTotal();
  {
    std::lock_guard<std::mutex> lock(mutex);
    latencies_us.clear();
  }

  sensor_msgs::Imu imu;
  imu.header.frame_id = "imu_link";
  imu.orientation.w = 1.0;
  imu.orientation_covariance[0] = -1.0;
  imu.angular_velocity_covariance = {1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4};
  nav_msgs::Odometry od;
  od.header.frame_id = "odom";
  od.child_frame_id = "base_link";
  od.pose.pose.orientation.w = 1.0;
  od.twist.covariance[0] = od.twist.covariance[35] = 4e-4;
  sensor_msgs::NavSatFix fix;
  fix.header.frame_id = "gps_link";
  fix.status.status = sensor_msgs::NavSatStatus::STATUS_FIX;
  fix.latitude = std::atof(argv[3]);
  fix.longitude = std::atof(argv[4]);
  fix.altitude = std::atof(argv[5]);
  fix.position_covariance = {0.0625, 0, 0, 0, 0.0625, 0, 0, 0, 0.25};
  fix.position_covariance_type = sensor_msgs::NavSatFix::COVARIANCE_TYPE_DIAGONAL_KNOWN;

  const ros::WallTime start = ros::WallTime::now();
  for (long i = 0; i < count && ros::ok(); ++i) {
    const ros::WallTime due = start + ros::WallDuration(static_cast<double>(i) / rate);
    while (ros::WallTime::now() < due) {
    }
    // Per five messages: IMU, odometry, IMU, odometry, GPS (the Python sender's mix).
    const ros::Time stamp = ros::Time::now();
    switch (i % 5) {
      case 0:
      case 2:
        imu.header.stamp = stamp;
        imu_pub.publish(imu);
        break;
      case 1:
      case 3:
        od.header.stamp = stamp;
        odom_pub.publish(od);
        break;
      default:
        fix.header.stamp = stamp;
        gps_pub.publish(fix);
    }
  }
  const double send_s = (ros::WallTime::now() - start).toSec();
  long got = receivedTotal() - before;
  ros::WallTime last_change = ros::WallTime::now();
  while (ros::ok() && got < count && (ros::WallTime::now() - last_change).toSec() < 3.0) {
    ros::WallDuration(0.005).sleep();
    const long now = receivedTotal() - before;
    if (now != got) {
      got = now;
      last_change = ros::WallTime::now();
    }
  }
  const double done_s = (ros::WallTime::now() - start).toSec();
  ros::WallDuration(0.3).sleep();
  std::vector<double> lat;
  {
    std::lock_guard<std::mutex> lock(mutex);
    lat = latencies_us;
  }
  std::printf(
      "sent %ld received %ld send_s %.4f done_s %.4f latency_median_us %.1f latency_p99_us %.1f "
      "estimates %zu\n",
      count, got, send_s, done_s, percentile(lat, 0.5), percentile(lat, 0.99), lat.size());
  return 0;
}
