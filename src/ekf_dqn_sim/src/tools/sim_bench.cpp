// Headless throughput of the core: N ticks of the scripted three-action policy
// on a world file, with and without rendering the camera every tick.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ekf_dqn_sim/scripted_policy.h"
#include "ekf_dqn_sim/simulator.h"

using namespace ekf_dqn_sim;

namespace {
struct Result {
  double ticks_per_s;
  int episodes;
};

Result run(const WorldConfig& world, SimConfig cfg, long ticks, bool camera) {
  cfg.camera.enabled = camera;
  Simulator sim(world, cfg);
  RgbdFrame frame;
  int episodes = 1;
  uint64_t checksum = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < ticks; ++i) {
    const auto& out = sim.output();
    if (out.mission.done) {
      sim.reset(static_cast<uint64_t>(episodes), true);
      ++episodes;
      continue;
    }
    const Vec2 goal = world.targets[out.mission.next_target].center;
    sim.step(paperActions()[scriptedAction(out.truth, goal)]);
    if (camera && sim.renderCamera(frame)) checksum += frame.rgb[frame.rgb.size() / 2];
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (checksum == 1) std::printf(" ");  // keeps the render from being optimised away
  return {ticks / s, episodes};
}
// rgb | depth (grey, 0..5 m; NaN red) side by side, binary PPM, for eyeballing.
void dumpFrame(const WorldConfig& world, const SimConfig& cfg, long tick, const char* path) {
  Simulator sim(world, cfg);
  for (long i = 0; i < tick && !sim.output().mission.done; ++i) {
    const auto& out = sim.output();
    sim.step(
        paperActions()[scriptedAction(out.truth, world.targets[out.mission.next_target].center)]);
  }
  RgbdFrame f;
  sim.renderCamera(f);
  FILE* fp = std::fopen(path, "wb");
  if (!fp) return;
  std::fprintf(fp, "P6\n%d %d\n255\n", 2 * f.width, f.height);
  for (int v = 0; v < f.height; ++v) {
    std::fwrite(&f.rgb[static_cast<size_t>(v) * f.width * 3], 1, f.width * 3, fp);
    for (int u = 0; u < f.width; ++u) {
      const float d = f.depth[static_cast<size_t>(v) * f.width + u];
      const unsigned char g =
          std::isnan(d) ? 0 : static_cast<unsigned char>(std::min(255.0f, d * 51.0f));
      const unsigned char px[3] = {static_cast<unsigned char>(std::isnan(d) ? 255 : g), g, g};
      std::fwrite(px, 1, 3, fp);
    }
  }
  std::fclose(fp);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: sim_bench WORLD.yaml [TICKS=20000] [CAMERA_TICKS=4000] "
                 "[FRAME.ppm [AT_TICK=0]]\n");
    return 2;
  }
  const WorldConfig world = loadWorldFile(argv[1]);
  const long ticks = argc > 2 ? std::atol(argv[2]) : 20000;
  const long cam_ticks = argc > 3 ? std::atol(argv[3]) : 4000;
  SimConfig cfg;
  if (argc > 4) dumpFrame(world, cfg, argc > 5 ? std::atol(argv[5]) : 0, argv[4]);
  const Result a = run(world, cfg, ticks, false);
  const Result b = run(world, cfg, cam_ticks, true);
  std::printf("| sim_bench %s | ticks | episodes | ticks/s |\n", world.name.c_str());
  std::printf("|---|---:|---:|---:|\n");
  std::printf("| core, all sensors, no camera | %ld | %d | %.0f |\n", ticks, a.episodes,
              a.ticks_per_s);
  std::printf("| core + camera %dx%d every tick | %ld | %d | %.0f |\n", cfg.camera.width,
              cfg.camera.height, cam_ticks, b.episodes, b.ticks_per_s);
  return 0;
}
