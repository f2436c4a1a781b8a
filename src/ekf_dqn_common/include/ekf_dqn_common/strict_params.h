// Strict reader of a node's private parameters, shared by simulator_node, ekf_node and
// safety_node. roscpp's param() keeps the default on a type mismatch and rounds a double
// into an int, and a misspelled key is silently ignored: here a value of the wrong XmlRpc
// type, an out-of-range value and a key no reader asked for are errors naming the resolved
// parameter (std::invalid_argument; each node's main exits 1 with it).
#pragma once

#include <ros/node_handle.h>
#include <ros/param.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ekf_dqn_common {

class StrictParams {
 public:
  // `doc`: where the node's parameters are documented, named in the unknown-key error.
  StrictParams(const ros::NodeHandle& pnh, std::string doc) : pnh_(pnh), doc_(std::move(doc)) {}

  // Each get() leaves `value` (the default) untouched and returns false when the parameter
  // is unset. int and uint32 take only an XmlRpc int, double an int or a double.
  bool get(const std::string& name, bool& value) {
    XmlRpc::XmlRpcValue v;
    if (!raw(name, v)) return false;
    if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean) wrongType(name, "a bool", v);
    value = static_cast<bool>(v);
    return true;
  }
  bool get(const std::string& name, int& value) {
    XmlRpc::XmlRpcValue v;
    if (!raw(name, v)) return false;
    if (v.getType() != XmlRpc::XmlRpcValue::TypeInt) wrongType(name, "an integer", v);
    value = static_cast<int>(v);
    return true;
  }
  bool get(const std::string& name, std::uint32_t& value) {
    int i = 0;
    if (!get(name, i)) return false;
    // The range (>= 1) is the caller's; a negative value must not wrap around first.
    if (i < 0) fail(name, ">= 1, got " + std::to_string(i));
    value = static_cast<std::uint32_t>(i);
    return true;
  }
  bool get(const std::string& name, double& value) {
    XmlRpc::XmlRpcValue v;
    if (!raw(name, v)) return false;
    if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      value = static_cast<double>(v);
    } else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
      value = static_cast<int>(v);
    } else {
      wrongType(name, "a number (double)", v);
    }
    return true;
  }
  bool get(const std::string& name, std::string& value) {
    XmlRpc::XmlRpcValue v;
    if (!raw(name, v)) return false;
    if (v.getType() != XmlRpc::XmlRpcValue::TypeString) wrongType(name, "a string", v);
    value = static_cast<std::string>(v);
    return true;
  }

  // The parameter, or `fallback` when it is unset.
  template <class T>
  T value(const std::string& name, T fallback) {
    get(name, fallback);
    return fallback;
  }
  std::string value(const std::string& name, const char* fallback) {
    return value<std::string>(name, fallback);
  }
  // The parameter; unset is an error (a value with no safe default).
  template <class T>
  T required(const std::string& name, const std::string& meaning) {
    T v{};
    if (!get(name, v)) fail(name, "set (" + meaning + ")");
    return v;
  }

  double positive(const std::string& name, double fallback) {
    const double v = value(name, fallback);
    if (!(std::isfinite(v) && v > 0.0)) fail(name, "> 0 (finite), got " + text(v));
    return v;
  }
  double nonNegative(const std::string& name, double fallback) {
    const double v = value(name, fallback);
    if (!(std::isfinite(v) && v >= 0.0)) fail(name, ">= 0 (finite), got " + text(v));
    return v;
  }
  double finite(const std::string& name, double fallback) {
    const double v = value(name, fallback);
    if (!std::isfinite(v)) fail(name, "finite, got " + text(v));
    return v;
  }
  int atLeast(const std::string& name, int fallback, int min) {
    const int v = value(name, fallback);
    if (v < min) fail(name, ">= " + std::to_string(min) + ", got " + std::to_string(v));
    return v;
  }

  // The raw value of a set parameter (any type); counts `name` as known.
  bool raw(const std::string& name, XmlRpc::XmlRpcValue& v) {
    known_.insert(name);
    return pnh_.hasParam(name) && pnh_.getParam(name, v);
  }
  // A key, or a whole subtree (a file shared with other nodes), this node accepts.
  void accept(const std::string& name) { known_.insert(name); }

  std::string resolve(const std::string& name) const { return pnh_.resolveName(name); }

  [[noreturn]] void fail(const std::string& name, const std::string& requirement) const {
    throw std::invalid_argument("parameter " + resolve(name) + " must be " + requirement);
  }

  // Private parameters no get(), raw() or accept() asked for, by resolved name.
  std::vector<std::string> unknown() const {
    std::vector<std::string> names, out;
    if (!ros::param::getParamNames(names)) return out;
    const std::string prefix = pnh_.getNamespace() + "/";
    for (const std::string& n : names) {
      if (n.compare(0, prefix.size(), prefix) == 0 && !isKnown(n.substr(prefix.size()))) {
        out.push_back(n);
      }
    }
    return out;
  }
  // Call after every read: throws listing each unknown key (a misspelling would otherwise
  // leave the default in force without a word).
  void rejectUnknown() const {
    const std::vector<std::string> names = unknown();
    if (names.empty()) return;
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown parameter" + std::string(names.size() > 1 ? "s " : " ") +
                                list + " (misspelled? every parameter is listed in " + doc_ + ")");
  }

 private:
  bool isKnown(const std::string& relative) const {
    // "a/b/c" is known when "a/b/c", "a/b" or "a" was asked for (a struct read whole).
    for (std::string n = relative;; n = n.substr(0, n.rfind('/'))) {
      if (known_.count(n)) return true;
      if (n.find('/') == std::string::npos) return false;
    }
  }

  static const char* typeName(const XmlRpc::XmlRpcValue& v) {
    switch (v.getType()) {
      case XmlRpc::XmlRpcValue::TypeBoolean:
        return "a bool";
      case XmlRpc::XmlRpcValue::TypeInt:
        return "an int";
      case XmlRpc::XmlRpcValue::TypeDouble:
        return "a double";
      case XmlRpc::XmlRpcValue::TypeString:
        return "a string";
      case XmlRpc::XmlRpcValue::TypeArray:
        return "a list";
      case XmlRpc::XmlRpcValue::TypeStruct:
        return "a dictionary";
      default:
        return "an unsupported type";
    }
  }

  static std::string text(double v) {
    std::ostringstream d;
    d << v;
    return d.str();
  }

  [[noreturn]] void wrongType(const std::string& name, const std::string& expected,
                              const XmlRpc::XmlRpcValue& v) const {
    std::ostringstream ss;
    ss << expected << ", got " << typeName(v);
    if (v.getType() == XmlRpc::XmlRpcValue::TypeString) {
      ss << " (\"" << static_cast<const std::string&>(v) << "\")";
    } else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      const std::string t = text(static_cast<double>(XmlRpc::XmlRpcValue(v)));
      // 5.0 shows as "5.0", not as the int-looking "5".
      ss << " (" << t << (t.find_first_of(".eEn") == std::string::npos ? ".0" : "") << ")";
    } else if (v.getType() != XmlRpc::XmlRpcValue::TypeArray &&
               v.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
      ss << " (" << v << ")";
    }
    fail(name, ss.str());
  }

  ros::NodeHandle pnh_;
  std::string doc_;
  std::set<std::string> known_;
};

}  // namespace ekf_dqn_common
