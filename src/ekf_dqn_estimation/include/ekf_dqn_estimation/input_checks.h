// Which field of an input is unusable, by name: the checks every ekf_node callback runs
// before a value reaches the filter, and the last check before anything is published.
// ROS-free: the node passes the message fields it reads, with their message names.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "ekf_dqn_estimation/ekf_core.h"

namespace ekf_dqn_estimation {

// A finite quaternion of unit length within this tolerance (MRPT throws on others).
constexpr double kQuaternionTolerance = 1e-3;

struct NamedValue {
  std::string name;  // the message field, e.g. "pose.pose.position.x"
  double value;
};

// Collects the problems of one message, each naming its field; empty = usable.
class FieldCheck {
 public:
  // Each value must be finite.
  FieldCheck& finite(std::initializer_list<NamedValue> fields);
  // values[i] for i in `indices` (all n when empty) must be finite: "name[i]".
  FieldCheck& finiteEntries(const std::string& name, const double* values, std::size_t n,
                            std::initializer_list<std::size_t> indices = {});
  // (x, y, z, w) must be a finite unit quaternion.
  FieldCheck& unitQuaternion(const std::string& name, double x, double y, double z, double w);

  bool ok() const { return problems_.empty(); }
  const std::vector<std::string>& problems() const { return problems_; }
  // "a is not finite (nan); b is not finite (inf)", or "" when ok().
  std::string describe() const;

 private:
  std::vector<std::string> problems_;
};

bool isUnitQuaternion(double x, double y, double z, double w);

// Output guard: the first non-finite value of what the node is about to publish, named
// ("state[0]", "covariance(3,4)", "prediction 2 state[1]"), or nullopt.
std::optional<std::string> nonFiniteEstimate(const StateVector& x, const StateMatrix& P,
                                             const std::string& what = "");
std::optional<std::string> nonFinitePredictions(const std::vector<PredictedEstimate>& predictions);

}  // namespace ekf_dqn_estimation
