#include "ekf_dqn_estimation/geo_datum.h"

#include <cmath>

#include <mrpt/math/TPoint3D.h>
#include <mrpt/topography/conversions.h>

namespace ekf_dqn_estimation {

Eigen::Vector3d geodeticToEnu(const GeoDatum& datum, double latitude, double longitude,
                              double altitude) {
  const mrpt::topography::TGeodeticCoords origin(datum.latitude, datum.longitude, datum.altitude);
  const mrpt::topography::TGeodeticCoords point(latitude, longitude, altitude);
  mrpt::math::TPoint3D enu;
  mrpt::topography::geodeticToENU_WGS84(point, enu, origin);
  return {enu.x, enu.y, enu.z};
}

bool validGeodetic(double latitude, double longitude, double altitude) {
  return std::isfinite(latitude) && std::isfinite(longitude) && std::isfinite(altitude) &&
         std::abs(latitude) <= 90.0 && std::abs(longitude) <= 180.0;
}

bool MapDatum::adopt(double latitude, double longitude, double altitude) {
  if (datum_ || !validGeodetic(latitude, longitude, altitude)) {
    return false;
  }
  datum_ = GeoDatum{latitude, longitude, altitude};
  return true;
}

bool MapDatum::set(const GeoDatum& datum) {
  if (!validGeodetic(datum.latitude, datum.longitude, datum.altitude)) {
    return false;
  }
  datum_ = datum;
  return true;
}

}  // namespace ekf_dqn_estimation
