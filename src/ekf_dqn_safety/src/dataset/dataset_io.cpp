#include "ekf_dqn_safety/dataset_io.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <stdexcept>

namespace ekf_dqn_safety {

ekf_dqn_sim::CameraConfig loadCameraConfig(const std::string& sensors_yaml) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(sensors_yaml);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(sensors_yaml + ": " + e.what());
  }
  const YAML::Node cam = root["camera"];
  if (!cam || !cam.IsMap()) throw std::runtime_error(sensors_yaml + ": no `camera:` block");
  ekf_dqn_sim::CameraConfig c;
  auto get = [&](const char* key, auto& value) {
    if (!cam[key]) return;
    try {
      value = cam[key].as<std::decay_t<decltype(value)>>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(sensors_yaml + ": camera/" + key + " has the wrong type");
    }
  };
  get("width", c.width);
  get("height", c.height);
  get("hfov_deg", c.hfov_deg);
  get("vfov_deg", c.vfov_deg);
  get("mount_x", c.mount_x);
  get("mount_y", c.mount_y);
  get("mount_z", c.mount_z);
  get("min_depth", c.min_depth);
  get("max_depth", c.max_depth);
  get("depth_noise_scale", c.depth_noise_scale);
  get("hole_probability", c.hole_probability);
  if (c.width < 8 || c.height < 8)
    throw std::runtime_error(sensors_yaml + ": camera width and height must be >= 8");
  return c;
}

FrameView frameView(const ekf_dqn_sim::RgbdFrame& f) {
  FrameView v;
  v.width = f.width;
  v.height = f.height;
  v.rgb_encoding = "rgb8";
  v.depth_encoding = "32FC1";
  v.rgb = f.rgb.data();
  v.rgb_step = static_cast<std::size_t>(3 * f.width);
  v.depth = f.depth.data();
  v.depth_step = sizeof(float) * f.width;
  return v;
}

DatasetWriter::DatasetWriter(const std::string& dir) : dir_(dir) {
  std::filesystem::create_directories(dir);
  rgb_.open(dir + "/rgb.u8", std::ios::binary);
  depth_.open(dir + "/depth.f32", std::ios::binary);
  labels_.open(dir + "/labels.csv");
  // Its own file, so labels.csv and meta.yaml stay what earlier tools and models read.
  columns_.open(dir + "/columns.csv");
  if (!rgb_ || !depth_ || !labels_ || !columns_)
    throw std::runtime_error("cannot write the dataset in " + dir);
  labels_ << "index,near,nearest_distance,nearest_pixels,people_visible,scene,world,x,y,theta\n";
}

void DatasetWriter::add(int index, const LabelledFrame& f) {
  rgb_.write(reinterpret_cast<const char*>(f.frame.rgb.data()),
             static_cast<std::streamsize>(f.frame.rgb.size()));
  depth_.write(reinterpret_cast<const char*>(f.frame.depth.data()),
               static_cast<std::streamsize>(f.frame.depth.size() * sizeof(float)));
  labels_ << index << ',' << (f.near ? 1 : 0) << ',' << f.nearest_distance << ','
          << f.nearest_pixels << ',' << f.people_visible << ',' << sceneName(f.scene) << ','
          << f.world << ',' << f.pose.x << ',' << f.pose.y << ',' << f.pose.theta << '\n';
  const int bins = static_cast<int>(f.column_person.size());
  if (bins_ < 0) {
    bins_ = bins;
    columns_ << "index";
    for (int b = 0; b < bins; ++b) columns_ << ",person_" << b;
    for (int b = 0; b < bins; ++b) columns_ << ",depth_" << b;
    columns_ << '\n';
  }
  if (bins != bins_ || f.column_depth.size() != f.column_person.size())
    throw std::runtime_error("frame " + std::to_string(index) + " has " + std::to_string(bins) +
                             " column bins, the dataset " + std::to_string(bins_));
  columns_ << index;
  for (int b = 0; b < bins; ++b) columns_ << ',' << int(f.column_person[static_cast<size_t>(b)]);
  for (int b = 0; b < bins; ++b) columns_ << ',' << f.column_depth[static_cast<size_t>(b)];
  columns_ << '\n';
}

void DatasetWriter::finish(const DatasetConfig& cfg, const DatasetStats& stats,
                           const std::string& command_line) {
  rgb_.close();
  depth_.close();
  labels_.close();
  columns_.close();
  if (!rgb_ || !depth_ || !labels_ || !columns_) throw std::runtime_error("write error in " + dir_);
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "command" << YAML::Value << command_line;
  y << YAML::Key << "frames" << YAML::Value << stats.frames;
  y << YAML::Key << "near_frames" << YAML::Value << stats.near;
  y << YAML::Key << "width" << YAML::Value << cfg.camera.width;
  y << YAML::Key << "height" << YAML::Value << cfg.camera.height;
  y << YAML::Key << "seed" << YAML::Value << cfg.seed;
  y << YAML::Key << "near_distance" << YAML::Value << cfg.near_distance;
  y << YAML::Key << "min_visible_fraction" << YAML::Value << cfg.min_visible_fraction;
  y << YAML::Key << "frames_per_world" << YAML::Value << cfg.frames_per_world;
  y << YAML::Key << "file_world_share" << YAML::Value << cfg.file_world_share;
  y << YAML::Key << "ambiguous_dropped" << YAML::Value << stats.ambiguous_dropped;
  y << YAML::Key << "rejected_draws" << YAML::Value << stats.rejected;
  y << YAML::EndMap;
  std::ofstream meta(dir_ + "/meta.yaml");
  meta << y.c_str() << '\n';
  if (!meta) throw std::runtime_error("cannot write " + dir_ + "/meta.yaml");
}

}  // namespace ekf_dqn_safety
