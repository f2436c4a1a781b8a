// For tests: tests/fixtures/wgs84_enu.yaml, WGS84 points with their ENU coordinates about the
// project's datum as PROJ computes them (scripts/make_geodesy_fixture.py). The simulator's and
// the EKF's MRPT conversions are checked against it, so every node agrees with the learner.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <string>
#include <vector>

namespace ekf_dqn_common {

struct Wgs84Fixture {
  std::array<double, 3> datum{};  // latitude deg, longitude deg, height m
  double tolerance_m = 0.0;
  // Each point: latitude, longitude, height, east, north, up.
  std::vector<std::array<double, 6>> points;
};

// Both grids of the file (the track's and the 10 km square's); throws YAML::Exception.
inline Wgs84Fixture loadWgs84Fixture(const std::string& path) {
  const YAML::Node root = YAML::LoadFile(path);
  Wgs84Fixture f;
  f.datum = root["datum"].as<std::array<double, 3>>();
  f.tolerance_m = root["tolerance_m"].as<double>();
  for (const char* set : {"track", "square_10km"})
    for (const auto& row : root[set]) f.points.push_back(row.as<std::array<double, 6>>());
  return f;
}

}  // namespace ekf_dqn_common
