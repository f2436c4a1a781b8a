// The sample frames training committed beside a model (samples_*.{u8,f32}, samples.yaml;
// person_columns_samples* for the column model):
// what PyTorch computed on them is what safety_core must compute.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "ekf_dqn_safety/preprocess.h"

struct ModelSamples {
  int frames = 0, width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::vector<float> depth, input;
  std::vector<int> near;
  std::vector<double> p_near_torch;

  YAML::Node yaml;  // the whole description, for the keys a model's samples add

  // prefix: "samples" (person_near) or "person_columns_samples".
  explicit ModelSamples(const std::string& dir, const std::string& prefix = "samples") {
    yaml = YAML::LoadFile(dir + "/" + prefix + ".yaml");
    frames = yaml["frames"].as<int>();
    width = yaml["width"].as<int>();
    height = yaml["height"].as<int>();
    if (yaml["near"]) near = yaml["near"].as<std::vector<int>>();
    if (yaml["p_near_torch"]) p_near_torch = yaml["p_near_torch"].as<std::vector<double>>();
    const std::size_t px = static_cast<std::size_t>(frames) * width * height;
    rgb = read<std::uint8_t>(dir + "/" + prefix + "_rgb.u8", px * 3);
    depth = read<float>(dir + "/" + prefix + "_depth.f32", px);
    input = read<float>(dir + "/" + prefix + "_input.f32", px * 4);
  }

  ekf_dqn_safety::FrameView view(int i) const {
    ekf_dqn_safety::FrameView f;
    f.width = width;
    f.height = height;
    f.rgb_encoding = "rgb8";
    f.depth_encoding = "32FC1";
    f.rgb = rgb.data() + static_cast<std::size_t>(i) * width * height * 3;
    f.rgb_step = static_cast<std::size_t>(width) * 3;
    f.depth = depth.data() + static_cast<std::size_t>(i) * width * height;
    f.depth_step = sizeof(float) * width;
    return f;
  }

 private:
  template <typename T>
  static std::vector<T> read(const std::string& path, std::size_t n) {
    std::vector<T> v(n);
    std::ifstream f(path, std::ios::binary);
    f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    if (!f) throw std::runtime_error(path + " is shorter than samples.yaml says");
    return v;
  }
};
