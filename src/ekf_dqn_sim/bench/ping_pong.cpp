// Bare transport baseline: "pong" echoes TwistStamped back, "ping N" sends
// one, waits for its echo, N times, and prints round trips per second.
#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_bench_ping_pong", ros::init_options::AnonymousName);
  const std::string role = argc > 1 ? argv[1] : "";
  ros::NodeHandle nh;
  if (role == "pong") {
    ros::Publisher pub = nh.advertise<geometry_msgs::TwistStamped>("pong", 10);
    ros::Subscriber sub = nh.subscribe<geometry_msgs::TwistStamped>(
        "ping", 10, [&pub](const geometry_msgs::TwistStamped::ConstPtr& m) { pub.publish(*m); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    ros::spin();
    return 0;
  }
  if (role != "ping") {
    std::fprintf(stderr, "usage: sim_bench_ping_pong pong | ping N\n");
    return 2;
  }
  const int n = argc > 2 ? std::atoi(argv[2]) : 5000;
  int count = 0;
  ros::Publisher pub = nh.advertise<geometry_msgs::TwistStamped>("ping", 10);
  geometry_msgs::TwistStamped msg;
  ros::WallTime start;
  ros::Subscriber sub = nh.subscribe<geometry_msgs::TwistStamped>(
      "pong", 10,
      [&](const geometry_msgs::TwistStamped::ConstPtr& m) {
        if (count == 0) start = ros::WallTime::now();
        if (++count >= n) {
          const double dt = (ros::WallTime::now() - start).toSec();
          std::printf("round_trips %d wall_s %.3f per_s %.0f\n", count, dt, (count - 1) / dt);
          std::fflush(stdout);
          ros::shutdown();
          return;
        }
        msg.header.seq = m->header.seq + 1;
        pub.publish(msg);
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  // One message in flight: kick once both links are up and have settled.
  while (ros::ok() && (pub.getNumSubscribers() == 0 || sub.getNumPublishers() == 0))
    ros::WallDuration(0.01).sleep();
  ros::WallDuration(0.3).sleep();
  pub.publish(msg);
  ros::spin();
  return 0;
}
