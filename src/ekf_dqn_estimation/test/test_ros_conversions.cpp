// ekf_node's input checks on the ROS messages (no roscore): NaN and Inf in every field of
// every input are caught and named, or the field is one the node never reads.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../src/node/ros_conversions.h"

namespace ekf_dqn_estimation {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class M>
struct Field {
  std::string name;
  std::function<double&(M&)> ref;
};

template <class M>
std::vector<Field<M>> entries(const std::string& name, std::size_t n,
                              std::function<double*(M&)> data) {
  std::vector<Field<M>> out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(
        {name + "[" + std::to_string(i) + "]", [data, i](M& m) -> double& { return data(m)[i]; }});
  }
  return out;
}

#define FIELD(M, path)                             \
  Field<M> {                                       \
#path, [](M & m) -> double& { return m.path; } \
  }

template <class M>
void append(std::vector<Field<M>>& a, const std::vector<Field<M>>& b) {
  a.insert(a.end(), b.begin(), b.end());
}

nav_msgs::Odometry goodOdom() {
  nav_msgs::Odometry m;
  m.pose.pose.orientation.w = 1.0;
  m.twist.twist.linear.x = 0.3;
  m.twist.covariance[0] = m.twist.covariance[35] = 1e-4;
  return m;
}

std::vector<Field<nav_msgs::Odometry>> odomFields() {
  using M = nav_msgs::Odometry;
  std::vector<Field<M>> f = {FIELD(M, pose.pose.position.x),    FIELD(M, pose.pose.position.y),
                             FIELD(M, pose.pose.position.z),    FIELD(M, pose.pose.orientation.x),
                             FIELD(M, pose.pose.orientation.y), FIELD(M, pose.pose.orientation.z),
                             FIELD(M, pose.pose.orientation.w), FIELD(M, twist.twist.linear.x),
                             FIELD(M, twist.twist.linear.y),    FIELD(M, twist.twist.linear.z),
                             FIELD(M, twist.twist.angular.x),   FIELD(M, twist.twist.angular.y),
                             FIELD(M, twist.twist.angular.z)};
  append(f, entries<M>("pose.covariance", 36, [](M& m) { return m.pose.covariance.data(); }));
  append(f, entries<M>("twist.covariance", 36, [](M& m) { return m.twist.covariance.data(); }));
  return f;
}

bool isTwist(const std::string& name) { return name.rfind("twist.", 0) == 0; }

TEST(InputChecks, OdometryPoseAndTwistNameEveryFieldTheyRead) {
  const SensorOverrides o;
  for (const auto& field : odomFields()) {
    for (double bad : {kNan, kInf, -kInf}) {
      nav_msgs::Odometry m = goodOdom();
      field.ref(m) = bad;
      const std::string pose = odomPoseProblem(m);
      const bool quaternion = field.name.find("orientation") != std::string::npos;
      if (field.name.rfind("pose.pose.", 0) == 0) {
        EXPECT_NE(pose.find(quaternion ? "pose.pose.orientation is not a finite unit quaternion"
                                       : field.name + " is not finite"),
                  std::string::npos)
            << field.name << ": " << pose;
        EXPECT_FALSE(toPose(m.pose.pose)) << field.name;  // never reaches map -> odom
      } else {
        EXPECT_EQ(pose, "") << field.name;
        EXPECT_TRUE(toPose(m.pose.pose)) << field.name;
      }
      // Moved from another child frame, every twist field is read; in base_link, the
      // ones the measurement uses (v, omega and their covariance entries).
      const std::string moved = odomTwistProblem(m, o, true);
      const std::string in_base = odomTwistProblem(m, o, false);
      if (isTwist(field.name)) {
        EXPECT_NE(moved.find(field.name + " is not finite"), std::string::npos) << field.name;
      } else {
        EXPECT_EQ(moved, "") << field.name;  // pose.covariance: not read
      }
      const bool read_in_base =
          field.name == "twist.twist.linear.x" || field.name == "twist.twist.angular.z" ||
          field.name == "twist.covariance[0]" || field.name == "twist.covariance[5]" ||
          field.name == "twist.covariance[30]" || field.name == "twist.covariance[35]";
      EXPECT_EQ(in_base.empty(), !read_in_base) << field.name << ": " << in_base;
    }
  }
}

TEST(InputChecks, ImuNamesEveryFieldItReads) {
  using M = sensor_msgs::Imu;
  std::vector<Field<M>> f = {FIELD(M, orientation.x),         FIELD(M, orientation.y),
                             FIELD(M, orientation.z),         FIELD(M, orientation.w),
                             FIELD(M, angular_velocity.x),    FIELD(M, angular_velocity.y),
                             FIELD(M, angular_velocity.z),    FIELD(M, linear_acceleration.x),
                             FIELD(M, linear_acceleration.y), FIELD(M, linear_acceleration.z)};
  append(f, entries<M>("orientation_covariance", 9,
                       [](M& m) { return m.orientation_covariance.data(); }));
  append(f, entries<M>("angular_velocity_covariance", 9,
                       [](M& m) { return m.angular_velocity_covariance.data(); }));
  append(f, entries<M>("linear_acceleration_covariance", 9,
                       [](M& m) { return m.linear_acceleration_covariance.data(); }));
  const SensorOverrides o;
  for (const auto& field : f) {
    for (double bad : {kNan, kInf}) {
      M m;
      m.orientation.w = 1.0;
      m.orientation_covariance[0] = m.orientation_covariance[8] = 0.01;
      m.angular_velocity_covariance[8] = 1e-4;
      field.ref(m) = bad;
      const bool accel = field.name.find("linear_acceleration") != std::string::npos;
      const std::string rotated = imuProblem(m, o, true);
      if (accel) {
        EXPECT_EQ(rotated, "") << field.name;  // never used by the filter
        continue;
      }
      const std::string expected = field.name.rfind("orientation.", 0) == 0
                                       ? "orientation is not a finite unit quaternion"
                                       : field.name + " is not finite";
      EXPECT_NE(rotated.find(expected), std::string::npos) << field.name << ": " << rotated;
      // In base_link only z, [8] and the quaternion are read.
      const std::string aligned = imuProblem(m, o, false);
      const bool read_aligned =
          field.name.rfind("orientation.", 0) == 0 || field.name == "angular_velocity.z" ||
          field.name == "angular_velocity_covariance[8]" ||
          field.name == "orientation_covariance[8]" || field.name == "orientation_covariance[0]";
      EXPECT_EQ(aligned.empty(), !read_aligned) << field.name << ": " << aligned;
    }
  }
  // No orientation (REP-145: covariance[0] == -1): the quaternion is not read.
  M m;
  m.orientation_covariance[0] = -1.0;
  m.orientation.w = kNan;
  EXPECT_EQ(imuProblem(m, o, true), "");
}

TEST(InputChecks, GpsNamesEveryFieldItReads) {
  using M = sensor_msgs::NavSatFix;
  std::vector<Field<M>> f = {FIELD(M, latitude), FIELD(M, longitude), FIELD(M, altitude)};
  append(f,
         entries<M>("position_covariance", 9, [](M& m) { return m.position_covariance.data(); }));
  SensorOverrides o;
  for (const auto& field : f) {
    for (double bad : {kNan, kInf}) {
      M m;
      m.position_covariance_type = M::COVARIANCE_TYPE_DIAGONAL_KNOWN;
      m.position_covariance[0] = m.position_covariance[4] = m.position_covariance[8] = 0.0625;
      field.ref(m) = bad;
      const std::string problem = gpsProblem(m, o);
      const bool read =
          field.name.find("covariance") == std::string::npos ||
          field.name == "position_covariance[0]" || field.name == "position_covariance[1]" ||
          field.name == "position_covariance[3]" || field.name == "position_covariance[4]";
      if (read) {
        EXPECT_NE(problem.find(field.name + " is not finite"), std::string::npos) << problem;
      } else {
        EXPECT_EQ(problem, "") << field.name;  // altitude variance, vertical terms: unused
      }
      // An unknown covariance is replaced by gps/sigma_if_unknown: not read.
      m.position_covariance_type = M::COVARIANCE_TYPE_UNKNOWN;
      EXPECT_EQ(gpsProblem(m, o).empty(), field.name.find("covariance") != std::string::npos);
    }
  }
}

TEST(InputChecks, InitialPoseAndCommandNameEveryField) {
  using M = geometry_msgs::PoseWithCovariance;
  std::vector<Field<M>> f = {FIELD(M, pose.position.x),    FIELD(M, pose.position.y),
                             FIELD(M, pose.position.z),    FIELD(M, pose.orientation.x),
                             FIELD(M, pose.orientation.y), FIELD(M, pose.orientation.z),
                             FIELD(M, pose.orientation.w)};
  append(f, entries<M>("covariance", 36, [](M& m) { return m.covariance.data(); }));
  for (const auto& field : f) {
    M m;
    m.pose.orientation.w = 1.0;
    m.covariance[0] = m.covariance[7] = m.covariance[35] = 0.01;
    field.ref(m) = kNan;
    const std::string problem = poseProblem(m, "pose.");
    EXPECT_NE(problem.find(field.name.find("orientation") != std::string::npos
                               ? "pose.pose.orientation is not a finite unit quaternion"
                               : "pose." + field.name + " is not finite"),
              std::string::npos)
        << problem;
    EXPECT_FALSE(toPosePdf(m)) << field.name;
  }
  geometry_msgs::TwistStamped cmd;
  EXPECT_EQ(commandProblem(cmd), "");
  cmd.twist.angular.z = kInf;
  EXPECT_EQ(commandProblem(cmd), "twist.angular.z is not finite (inf)");
}

TEST(OutputGuard, TransformMustBeFinite) {
  geometry_msgs::TransformStamped t;
  t.transform.rotation.w = 1.0;
  EXPECT_EQ(transformProblem(t), "");
  t.transform.translation.x = kNan;
  EXPECT_EQ(transformProblem(t), "translation.x is not finite (nan)");
}

}  // namespace
}  // namespace ekf_dqn_estimation
