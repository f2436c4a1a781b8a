#include "ekf_dqn_safety/model_info.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

namespace ekf_dqn_safety {

ModelInfo loadModelInfo(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    throw ModelError("model description " + yaml_path + " cannot be read");
  } catch (const YAML::Exception& e) {
    throw ModelError("model description " + yaml_path + ": " + e.what());
  }
  auto fail = [&](const std::string& key, const std::string& why) -> ModelError {
    return ModelError("model description " + yaml_path + ": " + key + " " + why);
  };
  auto need = [&](const char* key) {
    if (!root[key]) throw fail(key, "is missing");
    return root[key];
  };
  ModelInfo m;
  try {
    const std::filesystem::path onnx = need("onnx").as<std::string>();
    m.onnx_path = onnx.is_absolute()
                      ? onnx.string()
                      : (std::filesystem::path(yaml_path).parent_path() / onnx).string();
    m.width = need("input_width").as<int>();
    m.height = need("input_height").as<int>();
    m.depth_clip = need("depth_clip").as<float>();
    m.near_distance = need("near_distance").as<double>();
    m.arch = need("arch").as<std::string>();
    m.pretrained = need("pretrained").as<bool>();
    for (const char* key : {"mean", "std"}) {
      const YAML::Node v = need(key);
      if (!v.IsSequence() || v.size() != 4) throw fail(key, "must list 4 numbers (r, g, b, depth)");
      auto& dst = std::string(key) == "mean" ? m.mean : m.std;
      for (size_t i = 0; i < 4; ++i) dst[i] = v[i].as<float>();
    }
  } catch (const YAML::Exception& e) {
    throw ModelError("model description " + yaml_path + ": a value has the wrong type (" +
                     e.what() + ")");
  }
  if (m.width < 8 || m.height < 8) throw fail("input_width/input_height", "must be >= 8");
  if (!(m.depth_clip > 0)) throw fail("depth_clip", "must be > 0");
  for (float s : m.std)
    if (!(s > 0) || !std::isfinite(s)) throw fail("std", "entries must be finite and > 0");
  return m;
}

}  // namespace ekf_dqn_safety
