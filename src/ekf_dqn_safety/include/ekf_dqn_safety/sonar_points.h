// The sonar ring's PointCloud2 read without ROS types, so that its checks are unit-tested:
// the simulator publishes x, y, z and range as float32 per sonar, a reading at its maximum
// range meaning no echo.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ekf_dqn_safety/person_locator.h"

namespace ekf_dqn_safety {

struct CloudField {
  std::string name;
  std::uint32_t offset = 0;
  bool float32 = false;  // sensor_msgs/PointField FLOAT32
};

// A PointCloud2's layout and bytes, borrowed.
struct CloudView {
  std::vector<CloudField> fields;
  std::uint32_t point_step = 0;
  std::size_t points = 0;  // width * height
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;  // bytes of data
  bool big_endian = false;
};

// Returns (x, y in the cloud's frame) nearer than `range` (by the range field, or by x and y
// when the cloud has none); points with a non-finite x or y are skipped. A cloud without
// float32 x and y inside its point, big-endian, or shorter than its size says yields no points
// and a `problem` saying so (empty otherwise).
std::vector<PersonPoint> sonarPoints(const CloudView& cloud, double range, std::string* problem);

}  // namespace ekf_dqn_safety
