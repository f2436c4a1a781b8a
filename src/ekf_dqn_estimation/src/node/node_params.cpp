#include "node_params.h"

#include <ros/names.h>
#include <ros/param.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>

namespace ekf_dqn_estimation {

FuseMask fuseMask(StrictParams& p, const std::string& name, const FuseMask& fallback,
                  const FuseMask& allowed) {
  static const char* const kNames[kStateDim] = {"x", "y", "yaw", "v", "omega"};
  XmlRpc::XmlRpcValue value;
  if (!p.raw(name, value)) {
    return fallback;
  }
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray || value.size() != kStateDim) {
    p.fail(name, "a list of 5 bools [x, y, yaw, v, omega]");
  }
  FuseMask mask{};
  std::string can;
  for (int i = 0; i < kStateDim; ++i) {
    if (value[i].getType() != XmlRpc::XmlRpcValue::TypeBoolean) {
      p.fail(name, "a list of 5 bools [x, y, yaw, v, omega]");
    }
    mask[i] = static_cast<bool>(value[i]);
    if (allowed[i]) {
      can += (can.empty() ? "" : ", ") + std::string(kNames[i]);
    } else if (mask[i]) {
      p.fail(name, "true only for what this sensor measures (" + can + "), not " + kNames[i]);
    }
  }
  return mask;
}

CommandUse commandUse(StrictParams& p, const std::string& name) {
  XmlRpc::XmlRpcValue value;
  if (!p.raw(name, value)) {
    return CommandUse::kWhileFresh;
  }
  if (value.getType() == XmlRpc::XmlRpcValue::TypeBoolean) {
    return static_cast<bool>(value) ? CommandUse::kAlways : CommandUse::kNever;
  }
  if (value.getType() == XmlRpc::XmlRpcValue::TypeString &&
      static_cast<std::string>(value) == "auto") {
    return CommandUse::kWhileFresh;
  }
  p.fail(name, "true, false or 'auto'");
}

MapDatum mapDatum(StrictParams& p, const std::string& name) {
  XmlRpc::XmlRpcValue value;
  if (!p.raw(name, value)) {
    // No silent origin: the map frame would be somewhere else than the simulator's.
    p.fail(name,
           "set: 'auto' (the first valid fix) or {latitude, longitude, altitude} "
           "(config/datum.yaml)");
  }
  if (value.getType() == XmlRpc::XmlRpcValue::TypeString &&
      static_cast<std::string>(value) == "auto") {
    return MapDatum();
  }
  if (value.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    p.fail(name, "'auto' or {latitude, longitude, altitude}");
  }
  double d[3] = {0.0, 0.0, 0.0};
  const char* const keys[3] = {"latitude", "longitude", "altitude"};
  for (int i = 0; i < 3; ++i) {
    const std::string key = name + "/" + keys[i];
    if (!p.get(key, d[i])) {
      p.fail(key, "set (the datum has latitude, longitude and altitude)");
    }
    d[i] = p.finite(key, d[i]);
  }
  MapDatum datum;
  if (!datum.set(GeoDatum{d[0], d[1], d[2]})) {
    p.fail(name, "a WGS84 point (|latitude| <= 90, |longitude| <= 180)");
  }
  return datum;
}

double predictionPeriod(StrictParams& p, const std::string& name) {
  XmlRpc::XmlRpcValue value;
  if (!p.raw(name, value)) {
    p.fail(name,
           "set: seconds between horizons, or the name of the parameter that holds "
           "them (e.g. /simulator/control_period)");
  }
  if (value.getType() != XmlRpc::XmlRpcValue::TypeString) {
    return p.positive(name, 0.0);
  }
  const std::string source = ros::names::resolve(static_cast<std::string>(value));
  XmlRpc::XmlRpcValue v;
  if (!ros::param::get(source, v)) {
    p.fail(name, "seconds or a parameter name; it names " + source + ", which is not set");
  }
  double period = 0.0;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    period = static_cast<double>(v);
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    period = static_cast<int>(v);
  }
  if (!(std::isfinite(period) && period > 0.0)) {
    p.fail(name, "seconds or a parameter name; " + source + " is not a number > 0");
  }
  return period;
}

}  // namespace ekf_dqn_estimation
