#include "ekf_dqn_estimation/input_checks.h"

#include <cmath>
#include <sstream>

namespace ekf_dqn_estimation {

namespace {

std::string notFinite(const std::string& name, double value) {
  std::ostringstream ss;
  ss << name << " is not finite (" << value << ")";
  return ss.str();
}

}  // namespace

FieldCheck& FieldCheck::finite(std::initializer_list<NamedValue> fields) {
  for (const NamedValue& f : fields) {
    if (!std::isfinite(f.value)) {
      problems_.push_back(notFinite(f.name, f.value));
    }
  }
  return *this;
}

FieldCheck& FieldCheck::finiteEntries(const std::string& name, const double* values, std::size_t n,
                                      std::initializer_list<std::size_t> indices) {
  const auto check = [&](std::size_t i) {
    if (i < n && !std::isfinite(values[i])) {
      problems_.push_back(notFinite(name + "[" + std::to_string(i) + "]", values[i]));
    }
  };
  if (indices.size() == 0) {
    for (std::size_t i = 0; i < n; ++i) {
      check(i);
    }
  } else {
    for (std::size_t i : indices) {
      check(i);
    }
  }
  return *this;
}

bool isUnitQuaternion(double x, double y, double z, double w) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(w)) {
    return false;
  }
  return std::abs(std::sqrt(x * x + y * y + z * z + w * w) - 1.0) < kQuaternionTolerance;
}

FieldCheck& FieldCheck::unitQuaternion(const std::string& name, double x, double y, double z,
                                       double w) {
  if (!isUnitQuaternion(x, y, z, w)) {
    problems_.push_back(name + " is not a finite unit quaternion");
  }
  return *this;
}

std::string FieldCheck::describe() const {
  std::string out;
  for (const std::string& p : problems_) {
    out += (out.empty() ? "" : "; ") + p;
  }
  return out;
}

std::optional<std::string> nonFiniteEstimate(const StateVector& x, const StateMatrix& P,
                                             const std::string& what) {
  const std::string prefix = what.empty() ? "" : what + " ";
  for (int i = 0; i < kStateDim; ++i) {
    if (!std::isfinite(x(i))) {
      return notFinite(prefix + "state[" + std::to_string(i) + "]", x(i));
    }
  }
  for (int i = 0; i < kStateDim; ++i) {
    for (int j = 0; j < kStateDim; ++j) {
      if (!std::isfinite(P(i, j))) {
        return notFinite(prefix + "covariance(" + std::to_string(i) + "," + std::to_string(j) + ")",
                         P(i, j));
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> nonFinitePredictions(const std::vector<PredictedEstimate>& predictions) {
  for (const PredictedEstimate& e : predictions) {
    if (auto bad = nonFiniteEstimate(e.x, e.P, "prediction " + std::to_string(e.horizon))) {
      return bad;
    }
  }
  return std::nullopt;
}

}  // namespace ekf_dqn_estimation
