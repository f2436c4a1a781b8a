// Lockstep benchmark partner: answers every mission/status with a cmd_vel of
// the same stamp (constant forward command), resets on done, and after
// ~ticks prints the achieved ticks/s. With ~subscribe_sensors it also
// subscribes to every sensor topic so their serialisation is paid for.
#include <ekf_dqn_msgs/MissionStatus.h>
#include <ekf_dqn_msgs/ResetEpisode.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/PointCloud2.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

class Echo {
 public:
  Echo(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    pnh.param("ticks", ticks_, 5000);
    bool sensors = false;
    pnh.param("subscribe_sensors", sensors, false);
    cmd_ = nh.advertise<geometry_msgs::TwistStamped>("cmd_vel", 10);
    reset_ = nh.serviceClient<ekf_dqn_msgs::ResetEpisode>("sim/reset");
    // The simulator may still be starting; without its service we would deadlock on done.
    reset_.waitForExistence();
    status_ = nh.subscribe("mission/status", 10, &Echo::onStatus, this,
                           ros::TransportHints().tcpNoDelay());
    if (sensors) {
      sink<sensor_msgs::NavSatFix>(nh, "gps/fix");
      sink<sensor_msgs::Imu>(nh, "imu/data");
      sink<nav_msgs::Odometry>(nh, "wheel_odom");
      sink<sensor_msgs::PointCloud2>(nh, "sonar");
      sink<nav_msgs::Odometry>(nh, "ground_truth/odom");
      sink<sensor_msgs::Image>(nh, "camera/rgb/image_raw");
      sink<sensor_msgs::Image>(nh, "camera/depth/image_raw");
      sink<sensor_msgs::CameraInfo>(nh, "camera/rgb/camera_info");
      sink<geometry_msgs::PoseWithCovarianceStamped>(nh, "initialpose");
    }
  }

 private:
  template <typename M>
  void sink(ros::NodeHandle& nh, const std::string& topic) {
    sinks_.push_back(nh.subscribe<M>(
        topic, 10, [](const typename M::ConstPtr&) {}, ros::VoidConstPtr(),
        ros::TransportHints().tcpNoDelay()));
  }

  void onStatus(const ekf_dqn_msgs::MissionStatus::ConstPtr& s) {
    if (count_ == 0) start_ = ros::WallTime::now();
    if (++count_ >= ticks_) {
      const double dt = (ros::WallTime::now() - start_).toSec();
      std::printf("ticks %d episodes %u wall_s %.3f ticks_per_s %.0f\n", count_, s->episode + 1, dt,
                  (count_ - 1) / dt);
      std::fflush(stdout);
      ros::shutdown();
      return;
    }
    if (s->done) {
      ekf_dqn_msgs::ResetEpisode srv;
      srv.request.seed = s->episode + 1;
      for (int attempt = 0; attempt < 50 && !reset_.call(srv); ++attempt) {
        ROS_WARN("sim/reset failed, retrying");
        ros::WallDuration(0.1).sleep();
        reset_ = ros::NodeHandle().serviceClient<ekf_dqn_msgs::ResetEpisode>("sim/reset");
      }
      return;
    }
    geometry_msgs::TwistStamped c;
    c.header.stamp = s->header.stamp;
    c.twist.linear.x = 0.25;
    c.twist.angular.z = (s->tick / 40) % 2 ? 0.15 : -0.15;
    cmd_.publish(c);
  }

  int ticks_ = 5000, count_ = 0;
  ros::WallTime start_;
  ros::Publisher cmd_;
  ros::ServiceClient reset_;
  ros::Subscriber status_;
  std::vector<ros::Subscriber> sinks_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "bench_echo");
  ros::NodeHandle nh, pnh("~");
  Echo echo(nh, pnh);
  ros::spin();
  return 0;
}
