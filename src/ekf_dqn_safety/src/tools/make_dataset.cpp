// Writes a labelled RGB-D dataset for the person-near classifier (see README).
//   make_dataset --out DIR --frames N --seed S [--sensors config/sensors.yaml]
//                [--world FILE ...] [--file-world-share X] [--near-distance M]
//                [--min-visible-fraction F] [--frames-per-world K]
//                [--column-bins B] [--column-min-pixels P]
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "ekf_dqn_safety/dataset.h"
#include "ekf_dqn_safety/dataset_io.h"

namespace {

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "make_dataset: %s\nusage: make_dataset --out DIR --frames N --seed S "
               "[--sensors FILE] [--world FILE]... [--file-world-share X] [--near-distance M] "
               "[--min-visible-fraction F] [--frames-per-world K] "
               "[--column-bins B] [--column-min-pixels P]\n",
               why.c_str());
  std::exit(2);
}

double number(const std::string& flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0') usage(flag + " needs a number, got '" + text + "'");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  ekf_dqn_safety::DatasetConfig cfg;
  std::string out, sensors;
  std::vector<std::string> worlds;
  std::string command = "make_dataset";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) usage(flag + " needs a value");
    const char* v = argv[++i];
    if (flag == "--out")
      out = v;
    else if (flag == "--frames")
      cfg.frames = static_cast<int>(number(flag, v));
    else if (flag == "--seed")
      cfg.seed = static_cast<std::uint64_t>(number(flag, v));
    else if (flag == "--sensors")
      sensors = v;
    else if (flag == "--world")
      worlds.push_back(v);
    else if (flag == "--file-world-share")
      cfg.file_world_share = number(flag, v);
    else if (flag == "--near-distance")
      cfg.near_distance = number(flag, v);
    else if (flag == "--min-visible-fraction")
      cfg.min_visible_fraction = number(flag, v);
    else if (flag == "--frames-per-world")
      cfg.frames_per_world = static_cast<int>(number(flag, v));
    else if (flag == "--column-bins")
      cfg.column_bins = static_cast<int>(number(flag, v));
    else if (flag == "--column-min-pixels")
      cfg.column_min_pixels = static_cast<int>(number(flag, v));
    else
      usage("unknown option " + flag);
  }
  if (out.empty()) usage("--out is required");
  if (cfg.frames < 2) usage("--frames must be >= 2");
  try {
    if (!sensors.empty()) cfg.camera = ekf_dqn_safety::loadCameraConfig(sensors);
    for (const auto& w : worlds) cfg.file_worlds.push_back(ekf_dqn_sim::loadWorldFile(w));
    ekf_dqn_safety::DatasetGenerator gen(cfg);
    ekf_dqn_safety::DatasetWriter writer(out);
    for (int i = 0; i < cfg.frames; ++i) writer.add(i, gen.frame(i));
    writer.finish(cfg, gen.stats(), command);
    std::printf("make_dataset: %d frames (%d near) in %s; %d ambiguous draws dropped\n",
                gen.stats().frames, gen.stats().near, out.c_str(), gen.stats().ambiguous_dropped);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_dataset: %s\n", e.what());
    return 1;
  }
  return 0;
}
