// WGS84 -> local ENU (the map frame) around a fixed datum.
#pragma once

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

}  // namespace ekf_dqn_estimation
