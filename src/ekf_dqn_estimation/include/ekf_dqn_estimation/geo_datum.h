// WGS84 -> local ENU (the map frame) around a datum: fixed, or the first valid fix.
#pragma once

#include <optional>

#include <Eigen/Core>

namespace ekf_dqn_estimation {

struct GeoDatum {
  double latitude = 0.0;   // deg
  double longitude = 0.0;  // deg
  double altitude = 0.0;   // m, ellipsoidal
};

// East, north, up in metres of a WGS84 point relative to the datum.
Eigen::Vector3d geodeticToEnu(const GeoDatum& datum, double latitude, double longitude,
                              double altitude);

// Finite, latitude within +-90 deg, longitude within +-180 deg.
bool validGeodetic(double latitude, double longitude, double altitude);

// The map origin: given (config, service), or in auto mode the first valid fix offered.
class MapDatum {
 public:
  MapDatum() = default;  // auto
  explicit MapDatum(const GeoDatum& fixed) : datum_(fixed) {}
  bool known() const { return datum_.has_value(); }
  const GeoDatum& get() const { return *datum_; }
  // In auto mode without a datum yet, the fix becomes it; true when it did.
  bool adopt(double latitude, double longitude, double altitude);
  // false (unchanged) when not a valid geodetic point.
  bool set(const GeoDatum& datum);

 private:
  std::optional<GeoDatum> datum_;
};

}  // namespace ekf_dqn_estimation
