#include "ekf_dqn_sim/sensors.h"

#include <mrpt/topography/conversions.h>

#include <algorithm>
#include <cmath>

namespace ekf_dqn_sim {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kGravity = 9.80665;
}  // namespace

namespace {
// v on imu_link's axes from v on base_link's: R^T v, R the mount rotation.
std::array<double, 3> baseToMount(const ImuConfig& c, const std::array<double, 3>& v) {
  const double cr = std::cos(c.mount_roll), sr = std::sin(c.mount_roll);
  const double cp = std::cos(c.mount_pitch), sp = std::sin(c.mount_pitch);
  const double cy = std::cos(c.mount_yaw), sy = std::sin(c.mount_yaw);
  // R = Rz(yaw) Ry(pitch) Rx(roll).
  const double R[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                          {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                          {-sp, cp * sr, cp * cr}};
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) out[i] = R[0][i] * v[0] + R[1][i] * v[1] + R[2][i] * v[2];
  return out;
}
}  // namespace

std::array<double, 4> rpyQuaternion(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
          cr * cp * cy + sr * sp * sy};
}

int periodTicks(double rate_hz, double control_period) {
  if (rate_hz <= 0.0) return 1;
  return std::max(1, static_cast<int>(std::lround(1.0 / (rate_hz * control_period))));
}

void enuToWgs84(double e, double n, double u, double lat0, double lon0, double alt0, double& lat,
                double& lon, double& alt) {
  using namespace mrpt::topography;
  const TGeodeticCoords origin(lat0, lon0, alt0);
  TGeocentricCoords ecef;
  ENUToGeocentric(mrpt::math::TPoint3D(e, n, u), origin, ecef, TEllipsoid::Ellipsoid_WGS84());
  TGeodeticCoords out;
  geocentricToGeodetic(ecef, out, TEllipsoid::Ellipsoid_WGS84());
  lat = out.lat.decimal_value;
  lon = out.lon.decimal_value;
  alt = out.height;
  // MRPT's geocentric->geodetic step is off by millimetres; a few Newton steps
  // against geodeticToENU_WGS84 make the pair exact inverses, which the EKF relies on.
  constexpr double kA = 6378137.0, kE2 = 6.69437999014e-3;
  for (int i = 0; i < 3; ++i) {
    double ee, nn, uu;
    wgs84ToEnu(lat, lon, alt, lat0, lon0, alt0, ee, nn, uu);
    const double sl = std::sin(lat * kDeg);
    const double w = std::sqrt(1.0 - kE2 * sl * sl);
    const double rn = kA / w, rm = kA * (1.0 - kE2) / (w * w * w);
    lat += (n - nn) / (rm + alt) / kDeg;
    lon += (e - ee) / ((rn + alt) * std::cos(lat * kDeg)) / kDeg;
    alt += u - uu;
  }
}

void wgs84ToEnu(double lat, double lon, double alt, double lat0, double lon0, double alt0,
                double& e, double& n, double& u) {
  using namespace mrpt::topography;
  mrpt::math::TPoint3D p;
  geodeticToENU_WGS84(TGeodeticCoords(lat, lon, alt), p, TGeodeticCoords(lat0, lon0, alt0));
  e = p.x;
  n = p.y;
  u = p.z;
}

std::optional<GpsFix> GpsModel::measure(const Pose2D& truth) {
  // Draw every number even when the fix is dropped, so dropout does not shift
  // the noise of later fixes.
  const double ne = gauss(rng_, c_.sigma_horizontal);
  const double nn = gauss(rng_, c_.sigma_horizontal);
  const double nu = gauss(rng_, c_.sigma_vertical);
  const bool dropped = chance(rng_, c_.dropout);
  if (dropped) return std::nullopt;
  GpsFix f;
  f.east = truth.x + c_.bias_east + ne;
  f.north = truth.y + c_.bias_north + nn;
  if (c_.antenna_x != 0.0 || c_.antenna_y != 0.0) {
    const double c = std::cos(truth.theta), s = std::sin(truth.theta);
    f.east += c * c_.antenna_x - s * c_.antenna_y;
    f.north += s * c_.antenna_x + c * c_.antenna_y;
  }
  f.up = c_.antenna_height + nu;
  enuToWgs84(f.east, f.north, f.up, c_.datum_latitude, c_.datum_longitude, c_.datum_altitude,
             f.latitude, f.longitude, f.altitude);
  const double h2 = c_.sigma_horizontal * c_.sigma_horizontal;
  f.variance = {h2, h2, c_.sigma_vertical * c_.sigma_vertical};
  return f;
}

void ImuModel::reset(uint64_t seed) {
  rng_.seed(streamSeed(seed, "imu"));
  bias_ = gauss(rng_, c_.gyro_bias_initial);
}

std::optional<ImuSample> ImuModel::measure(const BodyTwist& truth, const BodyTwist& previous,
                                           double dt, bool due) {
  const double gz = gauss(rng_, c_.gyro_sigma);
  const double ax = gauss(rng_, c_.accel_sigma), ay = gauss(rng_, c_.accel_sigma),
               az = gauss(rng_, c_.accel_sigma);
  const bool dropped = chance(rng_, c_.dropout);
  ImuSample s;
  s.gyro_bias = bias_;
  s.gyro_z = truth.omega + bias_ + gz;
  // Tangential from the change of speed, centripetal from v * omega.
  s.accel = {(dt > 0 ? (truth.v - previous.v) / dt : 0.0) + ax, truth.v * truth.omega + ay,
             kGravity + az};
  s.gyro = {0.0, 0.0, s.gyro_z};
  if (c_.mount_roll != 0.0 || c_.mount_pitch != 0.0 || c_.mount_yaw != 0.0) {
    s.gyro = baseToMount(c_, s.gyro);
    s.accel = baseToMount(c_, s.accel);
  }
  s.gyro_variance = c_.gyro_sigma * c_.gyro_sigma;
  s.accel_variance = c_.accel_sigma * c_.accel_sigma;
  bias_ += gauss(rng_, c_.gyro_bias_walk * std::sqrt(std::max(dt, 0.0)));
  if (!due || dropped) return std::nullopt;
  return s;
}

void OdomModel::reset(uint64_t seed) {
  rng_.seed(streamSeed(seed, "odom"));
  s_ = OdomSample{};
}

std::optional<OdomSample> OdomModel::update(const WheelSpeeds& wheels, double dt, bool due) {
  const double sl = gauss(rng_, c_.slip_sigma), sr = gauss(rng_, c_.slip_sigma);
  const WheelSpeeds measured{wheels.left * (1.0 + sl), wheels.right * (1.0 + sr)};
  const BodyTwist tw = wheelsToTwist(measured, r_);
  s_.pose = integrateArc(s_.pose, tw, dt);
  s_.twist = tw;
  // Each wheel's rotation is off by slip_sigma relative: propagate to v, omega.
  const double dl = c_.slip_sigma * std::abs(wheels.left) * r_.wheel_radius;
  const double dr = c_.slip_sigma * std::abs(wheels.right) * r_.wheel_radius;
  const double var_v = (dl * dl + dr * dr) / 4.0 + 1e-6;
  const double var_w = (dl * dl + dr * dr) / (r_.wheel_separation * r_.wheel_separation) + 1e-6;
  s_.twist_variance = {var_v, var_w};
  s_.pose_variance[0] += var_v * dt * dt;
  s_.pose_variance[1] += var_v * dt * dt;
  s_.pose_variance[2] += var_w * dt * dt;
  if (!due) return std::nullopt;
  return s_;
}

const std::array<SonarMount, 16>& p3dxSonarRing() {
  // ARIA's p3dx.p positions (mm, deg) are relative to the turning centre,
  // which sits 40 mm ahead of the body centre; shifted so the ring lies on the
  // centred body box.
  static const std::array<SonarMount, 16> ring = [] {
    const double raw[16][3] = {
        {69, 136, 90},     {114, 119, 50},     {148, 78, 30},     {166, 27, 10},
        {166, -27, -10},   {148, -78, -30},    {114, -119, -50},  {69, -136, -90},
        {-157, -136, -90}, {-203, -119, -130}, {-237, -78, -150}, {-255, -27, -170},
        {-255, 27, 170},   {-237, 78, 150},    {-203, 119, 130},  {-157, 136, 90}};
    std::array<SonarMount, 16> r{};
    for (int i = 0; i < 16; ++i)
      r[i] = {raw[i][0] / 1000.0 + 0.04, raw[i][1] / 1000.0, raw[i][2] * kDeg};
    return r;
  }();
  return ring;
}

std::optional<SonarScan> SonarModel::measure(const Pose2D& truth, const RayFn& ray) {
  SonarScan scan;
  const double c = std::cos(truth.theta), s = std::sin(truth.theta);
  const auto& ring = p3dxSonarRing();
  const int n = std::max(1, c_.rays_per_sonar);
  for (size_t i = 0; i < ring.size(); ++i) {
    const auto& m = ring[i];
    const double ox = truth.x + c * m.x - s * m.y, oy = truth.y + s * m.x + c * m.y;
    double best = c_.max_range;
    for (int k = 0; k < n; ++k) {
      const double off = n == 1 ? 0.0 : (k / double(n - 1) - 0.5) * c_.beam_width_deg * kDeg;
      const double a = truth.theta + m.yaw + off;
      const double d = ray(ox, oy, c_.height, std::cos(a), std::sin(a), c_.max_range);
      if (d >= 0.0) best = std::min(best, d);
    }
    const double noise = gauss(rng_, c_.sigma);
    const bool missed = chance(rng_, c_.dropout);
    double r = best < c_.max_range ? best + noise : c_.max_range;
    if (missed) r = c_.max_range;
    scan.range[i] = std::clamp(r, c_.min_range, c_.max_range);
  }
  return scan;
}

}  // namespace ekf_dqn_sim
