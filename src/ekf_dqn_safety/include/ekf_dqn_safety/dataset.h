// Labelled RGB-D frames for the "person near" classifier, rendered by the simulator's
// own camera model (sim_core) from random robot poses in random worlds with random
// people. Labels come from the renderer's ground-truth person mask, never from a model.
// ROS-free: the dataset tool and the accuracy test both use it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ekf_dqn_sim/camera.h"
#include "ekf_dqn_sim/world_config.h"

namespace ekf_dqn_safety {

struct DatasetConfig {
  int frames = 1000;
  std::uint64_t seed = 0;
  // A person is "near" when the horizontal distance from the camera to their surface
  // is at most this and they cover at least min_visible_fraction of the frame.
  double near_distance = 1.2;
  double min_visible_fraction = 0.03;
  double min_distance = 0.3, max_distance = 6.0;  // where sampled people stand
  int frames_per_world = 40;
  // Worlds from files (e.g. the track), used for `file_world_share` of the frames;
  // the rest come from procedurally generated rooms.
  std::vector<ekf_dqn_sim::WorldConfig> file_worlds;
  double file_world_share = 0.0;
  ekf_dqn_sim::CameraConfig camera;
  // Where people are, for the column locator: the image is cut into `column_bins` equal
  // vertical strips; a strip is positive when at least `column_min_pixels` of its pixels
  // show a person whose true depth is within the camera's range (a person beyond it has no
  // depth reading, so the locator could not place them). Labels only: the draw is unchanged.
  int column_bins = 20;
  int column_min_pixels = 2;
};

// How the scene of a frame was set up; the label still comes from the render.
enum class Scene { kNear, kFar, kEmpty, kBeside, kOccluded };
const char* sceneName(Scene s);

struct LabelledFrame {
  ekf_dqn_sim::RgbdFrame frame;  // with the camera's depth noise, range limits and holes
  bool near = false;
  // The visible person nearest to the camera (distance to the surface, m) and how many
  // pixels of them are seen; distance < 0 when no person is visible.
  double nearest_distance = -1.0;
  int nearest_pixels = 0;
  int people_visible = 0;
  // Per column bin (DatasetConfig::column_bins): 1 when a person in the camera's range is
  // seen there, and the nearest such person pixel's noise-free depth along the optical axis
  // (m; -1 when the bin is negative).
  std::vector<std::uint8_t> column_person;
  std::vector<float> column_depth;
  Scene scene = Scene::kEmpty;
  std::string world;
  ekf_dqn_sim::Pose2D pose;
};

struct DatasetStats {
  int frames = 0, near = 0;
  int ambiguous_dropped = 0;  // a near person covered 0 < pixels < min_visible_fraction
  int rejected = 0;           // render gave the other class than the one being drawn
};

// A room of random size with random obstacles, floor discs and colours; no people.
ekf_dqn_sim::WorldConfig randomRoom(std::uint64_t seed);

class DatasetGenerator {
 public:
  explicit DatasetGenerator(DatasetConfig config);
  // Frame i of the dataset: a pure function of (config, i). Even i are "near" frames,
  // odd i are not, so any prefix is balanced.
  LabelledFrame frame(int i);
  const DatasetStats& stats() const { return stats_; }
  const DatasetConfig& config() const { return cfg_; }

 private:
  DatasetConfig cfg_;
  DatasetStats stats_;
};

}  // namespace ekf_dqn_safety
