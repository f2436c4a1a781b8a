#include "strict_params.h"

#include <ros/param.h>

#include <vector>

namespace ekf_dqn_safety {

void StrictParams::rejectUnknown() const {
  std::vector<std::string> names;
  if (!ros::param::getParamNames(names)) return;
  const std::string prefix = pnh_.getNamespace() + "/";
  std::string unknown;
  for (const auto& n : names) {
    if (n.compare(0, prefix.size(), prefix) != 0) continue;
    if (!known_.count(n.substr(prefix.size()))) unknown += (unknown.empty() ? "" : ", ") + n;
  }
  if (!unknown.empty())
    throw std::invalid_argument("unknown parameter(s) " + unknown +
                                " (misspelled? see the ekf_dqn_safety README)");
}

}  // namespace ekf_dqn_safety
