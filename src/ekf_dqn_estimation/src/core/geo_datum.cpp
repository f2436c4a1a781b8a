#include "ekf_dqn_estimation/geo_datum.h"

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

}  // namespace ekf_dqn_estimation
