#include "node_params.h"

#include <cmath>
#include <stdexcept>

#include <xmlrpcpp/XmlRpcValue.h>

namespace ekf_dqn_estimation {

namespace {

// roscpp's getParam converts more than it should (a double to int by rounding), so the
// XmlRpc type is checked here: int only from an int, double from a double or an int.
template <class T>
struct ParamType;
template <>
struct ParamType<bool> {
  static constexpr const char* kName = "a bool";
  static bool matches(XmlRpc::XmlRpcValue::Type t) { return t == XmlRpc::XmlRpcValue::TypeBoolean; }
  static bool get(XmlRpc::XmlRpcValue& v) { return static_cast<bool>(v); }
};
template <>
struct ParamType<int> {
  static constexpr const char* kName = "an integer";
  static bool matches(XmlRpc::XmlRpcValue::Type t) { return t == XmlRpc::XmlRpcValue::TypeInt; }
  static int get(XmlRpc::XmlRpcValue& v) { return static_cast<int>(v); }
};
template <>
struct ParamType<double> {
  static constexpr const char* kName = "a number";
  static bool matches(XmlRpc::XmlRpcValue::Type t) {
    return t == XmlRpc::XmlRpcValue::TypeDouble || t == XmlRpc::XmlRpcValue::TypeInt;
  }
  static double get(XmlRpc::XmlRpcValue& v) {
    return v.getType() == XmlRpc::XmlRpcValue::TypeInt ? static_cast<int>(v)
                                                       : static_cast<double>(v);
  }
};
template <>
struct ParamType<std::string> {
  static constexpr const char* kName = "a string";
  static bool matches(XmlRpc::XmlRpcValue::Type t) { return t == XmlRpc::XmlRpcValue::TypeString; }
  static std::string get(XmlRpc::XmlRpcValue& v) { return static_cast<std::string>(v); }
};

}  // namespace

[[noreturn]] void badParameter(const ros::NodeHandle& nh, const std::string& name,
                               const std::string& requirement) {
  throw std::invalid_argument("ekf_node: parameter " + nh.resolveName(name) + " must be " +
                              requirement);
}

// The parameter, or the fallback when it is not set; a parameter that is set with the
// wrong type (e.g. 2.0 for an integer, a quoted number) is an error, never the default.
template <class T>
T param(const ros::NodeHandle& nh, const std::string& name, const T& fallback) {
  XmlRpc::XmlRpcValue value;
  if (!nh.getParam(name, value)) {
    return fallback;
  }
  if (!ParamType<T>::matches(value.getType())) {
    badParameter(nh, name, ParamType<T>::kName);
  }
  return ParamType<T>::get(value);
}

std::string param(const ros::NodeHandle& nh, const std::string& name, const char* fallback) {
  return param<std::string>(nh, name, fallback);
}

double nonNegative(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  const double v = param(nh, name, fallback);
  if (!(std::isfinite(v) && v >= 0.0)) {
    badParameter(nh, name, ">= 0, got " + std::to_string(v));
  }
  return v;
}

double positive(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  const double v = param(nh, name, fallback);
  if (!(std::isfinite(v) && v > 0.0)) {
    badParameter(nh, name, "> 0, got " + std::to_string(v));
  }
  return v;
}

double finite(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  const double v = param(nh, name, fallback);
  if (!std::isfinite(v)) {
    badParameter(nh, name, "finite");
  }
  return v;
}

int atLeast(const ros::NodeHandle& nh, const std::string& name, int fallback, int min) {
  const int v = param(nh, name, fallback);
  if (v < min) {
    badParameter(nh, name, ">= " + std::to_string(min) + ", got " + std::to_string(v));
  }
  return v;
}

template bool param<bool>(const ros::NodeHandle&, const std::string&, const bool&);
template int param<int>(const ros::NodeHandle&, const std::string&, const int&);
template double param<double>(const ros::NodeHandle&, const std::string&, const double&);
template std::string param<std::string>(const ros::NodeHandle&, const std::string&,
                                        const std::string&);

FuseMask fuseMask(const ros::NodeHandle& nh, const std::string& name, const FuseMask& fallback,
                  const FuseMask& allowed) {
  static const char* const kNames[kStateDim] = {"x", "y", "yaw", "v", "omega"};
  XmlRpc::XmlRpcValue value;
  if (!nh.getParam(name, value)) {
    return fallback;
  }
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray || value.size() != kStateDim) {
    badParameter(nh, name, "a list of 5 bools [x, y, yaw, v, omega]");
  }
  FuseMask mask{};
  std::string can;
  for (int i = 0; i < kStateDim; ++i) {
    if (value[i].getType() != XmlRpc::XmlRpcValue::TypeBoolean) {
      badParameter(nh, name, "a list of 5 bools [x, y, yaw, v, omega]");
    }
    mask[i] = static_cast<bool>(value[i]);
    if (allowed[i]) {
      can += (can.empty() ? "" : ", ") + std::string(kNames[i]);
    } else if (mask[i]) {
      badParameter(nh, name,
                   "true only for what this sensor measures (" + can + "), not " + kNames[i]);
    }
  }
  return mask;
}

CommandUse commandUse(const ros::NodeHandle& nh, const std::string& name) {
  XmlRpc::XmlRpcValue value;
  if (!nh.getParam(name, value)) {
    return CommandUse::kWhileFresh;
  }
  if (value.getType() == XmlRpc::XmlRpcValue::TypeBoolean) {
    return static_cast<bool>(value) ? CommandUse::kAlways : CommandUse::kNever;
  }
  if (value.getType() == XmlRpc::XmlRpcValue::TypeString &&
      static_cast<std::string>(value) == "auto") {
    return CommandUse::kWhileFresh;
  }
  badParameter(nh, name, "true, false or 'auto'");
}

MapDatum mapDatum(const ros::NodeHandle& nh, const std::string& name) {
  XmlRpc::XmlRpcValue value;
  if (!nh.getParam(name, value)) {
    return MapDatum();
  }
  if (value.getType() == XmlRpc::XmlRpcValue::TypeString &&
      static_cast<std::string>(value) == "auto") {
    return MapDatum();
  }
  if (value.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    badParameter(nh, name, "'auto' or {latitude, longitude, altitude}");
  }
  const GeoDatum d{finite(nh, name + "/latitude", 0.0), finite(nh, name + "/longitude", 0.0),
                   finite(nh, name + "/altitude", 0.0)};
  MapDatum datum;
  if (!datum.set(d)) {
    badParameter(nh, name, "a WGS84 point (|latitude| <= 90, |longitude| <= 180)");
  }
  return datum;
}

}  // namespace ekf_dqn_estimation
