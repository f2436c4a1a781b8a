// Noise models of the non-camera sensors. Each model owns its random stream
// and is fed the ground truth of the tick by the Simulator.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "ekf_dqn_sim/diff_drive.h"
#include "ekf_dqn_sim/rng.h"
#include "ekf_dqn_sim/types.h"

namespace ekf_dqn_sim {

// Every sensor publishes on ticks where (episode tick % period_ticks == 0);
// period_ticks = round(1 / (rate_hz * control_period)), at least 1.
int periodTicks(double rate_hz, double control_period);

struct GpsConfig {
  bool enabled = true;
  double rate_hz = 5.0;
  double sigma_horizontal = 0.25;  // m, per axis (east, north)
  double sigma_vertical = 0.5;     // m
  double bias_east = 0.0, bias_north = 0.0;
  double dropout = 0.0;  // probability a due fix is not published
  // Map origin; config/datum.yaml is the source (required by simulator_node, test SharedFacts).
  double datum_latitude = 40.4168;  // deg
  double datum_longitude = -3.7038;
  double datum_altitude = 650.0;  // m
  double antenna_height = 0.5;    // m above base_link (gps_link)
  double antenna_x = 0.0;         // m, gps_link in base_link: the fix is the antenna's position
  double antenna_y = 0.0;
};

struct GpsFix {
  double latitude = 0, longitude = 0, altitude = 0;
  double east = 0, north = 0, up = 0;  // the noisy point in map, for tests
  std::array<double, 3> variance{};    // E, N, U
};

class GpsModel {
 public:
  explicit GpsModel(const GpsConfig& c) : c_(c) {}
  void reset(uint64_t seed) { rng_.seed(streamSeed(seed, "gps")); }
  std::optional<GpsFix> measure(const Pose2D& truth);

 private:
  GpsConfig c_;
  Rng rng_;
};

// ENU (map) <-> WGS84 through MRPT topography.
void enuToWgs84(double e, double n, double u, double lat0, double lon0, double alt0, double& lat,
                double& lon, double& alt);
void wgs84ToEnu(double lat, double lon, double alt, double lat0, double lon0, double alt0,
                double& e, double& n, double& u);

struct ImuConfig {
  bool enabled = true;
  double rate_hz = 10.0;
  double gyro_sigma = 0.01;          // rad/s white noise
  double gyro_bias_initial = 0.002;  // rad/s, sigma of the bias at reset
  double gyro_bias_walk = 0.0005;    // rad/s/sqrt(s), bias random walk
  double accel_sigma = 0.05;         // m/s^2
  double dropout = 0.0;
  // imu_link in base_link; the data is reported on imu_link's axes (REP-145).
  double mount_x = 0.0, mount_y = 0.0, mount_z = 0.15;          // m
  double mount_roll = 0.0, mount_pitch = 0.0, mount_yaw = 0.0;  // rad, fixed-axis X-Y-Z
};

// Quaternion (x, y, z, w) of fixed-axis roll, pitch, yaw (REP-103).
std::array<double, 4> rpyQuaternion(double roll, double pitch, double yaw);

struct ImuSample {
  double gyro_z = 0.0;            // base_link z (the yaw rate with bias and noise)
  std::array<double, 3> gyro{};   // on imu_link's axes: what is published
  std::array<double, 3> accel{};  // imu_link axes, includes +g on base z like a real IMU
  double gyro_bias = 0.0;         // current true bias, for tests
  double gyro_variance = 0.0, accel_variance = 0.0;
};

class ImuModel {
 public:
  explicit ImuModel(const ImuConfig& c) : c_(c) {}
  void reset(uint64_t seed);
  // dt: time since the previous call (one control period); advances the bias.
  std::optional<ImuSample> measure(const BodyTwist& truth, const BodyTwist& previous, double dt,
                                   bool due);

 private:
  ImuConfig c_;
  Rng rng_;
  double bias_ = 0.0;
};

struct OdomConfig {
  bool enabled = true;
  double rate_hz = 10.0;
  double slip_sigma = 0.02;  // relative error of each wheel's rotation per tick
};

struct OdomSample {
  Pose2D pose;  // integrated in odom, starting at the origin each episode
  BodyTwist twist;
  std::array<double, 3> pose_variance{};   // x, y, yaw
  std::array<double, 2> twist_variance{};  // v, omega
};

class OdomModel {
 public:
  OdomModel(const OdomConfig& c, const RobotParams& r) : c_(c), r_(r) {}
  void reset(uint64_t seed);
  // Integrates the encoders every tick; returns a sample only when due.
  std::optional<OdomSample> update(const WheelSpeeds& wheels, double dt, bool due);
  const OdomSample& state() const { return s_; }

 private:
  OdomConfig c_;
  RobotParams r_;
  Rng rng_;
  OdomSample s_;
};

struct SonarConfig {
  bool enabled = true;
  double rate_hz = 10.0;
  double min_range = 0.15, max_range = 5.0;
  double sigma = 0.01;           // m
  double dropout = 0.0;          // probability of a missed echo (reads max_range)
  double beam_width_deg = 15.0;  // cone covered by rays_per_sonar rays
  int rays_per_sonar = 1;
  double height = 0.19;  // m above the floor
};

struct SonarMount {
  double x, y, yaw;  // in base_link
};

// The 16 P3-DX sonars (ARIA p3dx parameters): 0..7 front ring from left (+90 deg)
// to right (-90 deg), 8..15 rear ring from right (-90 deg) to left (+90 deg).
const std::array<SonarMount, 16>& p3dxSonarRing();

struct SonarScan {
  std::array<double, 16> range{};  // m; max_range when nothing echoes
};

// ray(origin x, y, height z, unit direction dx, dy, max_range) -> distance to the first
// echo or -1 (RayCaster::horizontalRange).
using RayFn = std::function<double(double, double, double, double, double, double)>;

class SonarModel {
 public:
  explicit SonarModel(const SonarConfig& c) : c_(c) {}
  void reset(uint64_t seed) { rng_.seed(streamSeed(seed, "sonar")); }
  std::optional<SonarScan> measure(const Pose2D& truth, const RayFn& ray);

 private:
  SonarConfig c_;
  Rng rng_;
};

}  // namespace ekf_dqn_sim
