// Typed reads of the node's private parameters: roscpp's param() would keep the default
// silently on a type mismatch, and an unknown (misspelled) key would go unnoticed.
#pragma once

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <set>
#include <stdexcept>
#include <string>

namespace ekf_dqn_safety {

class StrictParams {
 public:
  explicit StrictParams(const ros::NodeHandle& pnh) : pnh_(pnh) {}

  void get(const std::string& name, bool& value) { read(name, value, "a bool", isBool); }
  void get(const std::string& name, int& value) { read(name, value, "an int", isInt); }
  void get(const std::string& name, std::string& value) { read(name, value, "a string", isString); }
  void get(const std::string& name, double& value) {
    known_.insert(name);
    XmlRpc::XmlRpcValue v;
    if (!pnh_.getParam(name, v)) return;
    if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
      value = static_cast<int>(v);
    else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
      value = static_cast<double>(v);
    else
      fail(name, "a number");
  }
  // Throws naming every private parameter that no get() asked for.
  void rejectUnknown() const;

 private:
  static bool isBool(const XmlRpc::XmlRpcValue& v) {
    return v.getType() == XmlRpc::XmlRpcValue::TypeBoolean;
  }
  static bool isInt(const XmlRpc::XmlRpcValue& v) {
    return v.getType() == XmlRpc::XmlRpcValue::TypeInt;
  }
  static bool isString(const XmlRpc::XmlRpcValue& v) {
    return v.getType() == XmlRpc::XmlRpcValue::TypeString;
  }
  template <typename T, typename Check>
  void read(const std::string& name, T& value, const char* want, Check ok) {
    known_.insert(name);
    XmlRpc::XmlRpcValue v;
    if (!pnh_.getParam(name, v)) return;
    if (!ok(v)) fail(name, want);
    value = static_cast<T>(v);
  }
  [[noreturn]] void fail(const std::string& name, const char* want) const {
    throw std::invalid_argument("parameter " + pnh_.resolveName(name) + " must be " + want);
  }
  ros::NodeHandle pnh_;
  std::set<std::string> known_;
};

}  // namespace ekf_dqn_safety
