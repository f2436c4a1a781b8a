// Headless throughput of the core: N ticks of the scripted three-action policy
// on a world file, with and without rendering the camera every tick. Ticks per second of
// wall time, and per second of this process's CPU time: the second is what the core costs
// and barely moves when other processes share the cores (this thread's CPU time: library
// thread pools that only wait are not the core's cost).
#include <ekf_dqn_common/cpu_clock.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "ekf_dqn_sim/geometry.h"
#include "ekf_dqn_sim/scripted_policy.h"
#include "ekf_dqn_sim/simulator.h"

using namespace ekf_dqn_sim;

namespace {
struct Result {
  double ticks_per_s;
  double ticks_per_cpu_s;
  int episodes;
};

Result run(const WorldConfig& world, SimConfig cfg, long ticks, bool camera) {
  cfg.camera.enabled = camera;
  Simulator sim(world, cfg);
  RgbdFrame frame;
  int episodes = 1;
  uint64_t checksum = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = ekf_dqn_common::threadCpuSeconds();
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
  const double cpu = ekf_dqn_common::threadCpuSeconds() - cpu0;
  if (checksum == 1) std::printf(" ");  // keeps the render from being optimised away
  return {ticks / s, ticks / cpu, episodes};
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
// `world` plus n people on free points of a 0.42 m grid, each going back and forth over
// 0.2 m: scripted (`reverse`, 0.4 m/s) or social (0.8 m/s): the cost of people per tick.
WorldConfig withPeople(WorldConfig world, int n, bool social) {
  world.people.clear();
  const Vec2 s{world.start.pose.x, world.start.pose.y};
  for (double y = -20.0; y < 20.0 && static_cast<int>(world.people.size()) < n; y += 0.42) {
    for (double x = -20.0; x < 20.0 && static_cast<int>(world.people.size()) < n; x += 0.42) {
      bool free = std::hypot(x - s.x, y - s.y) > 1.0;
      for (const auto& b : world.boxes)
        free =
            free && circleBoxDistance({x, y}, b) > 0.2 && circleBoxDistance({x + 0.2, y}, b) > 0.2;
      // Inside the room: between walls on both sides along x.
      int left = 0, right = 0;
      for (const auto& b : world.boxes) {
        if (!b.is_wall || std::abs(y - b.center.y) > b.size_y / 2) continue;
        (b.center.x < x ? left : right)++;
      }
      if (!free || !left || !right) continue;
      PersonSpec p;
      p.name = "p" + std::to_string(world.people.size());
      p.radius = 0.12;
      p.height = 1.7;
      p.path = {{x, y}, {x + 0.2, y}};
      p.mode = social ? PathMode::kSocial : PathMode::kReverse;
      p.speed = social ? 0.8 : 0.4;
      p.social.route = Route::kReverse;
      world.people.push_back(p);
    }
  }
  return world;
}

int people(const WorldConfig& world, int n, long ticks) {
  std::printf(
      "| sim_bench %s + %d people, camera off | ticks | episodes | ticks/s | ticks/CPU-s |\n",
      world.name.c_str(), n);
  std::printf("|---|---:|---:|---:|---:|\n");
  for (const bool social : {false, true}) {
    const WorldConfig w = withPeople(world, n, social);
    const Result r = run(w, SimConfig{}, ticks, false);
    std::printf("| %zu %s people | %ld | %d | %.0f | %.0f |\n", w.people.size(),
                social ? "social" : "scripted", ticks, r.episodes, r.ticks_per_s,
                r.ticks_per_cpu_s);
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc >= 4 && std::string(argv[1]) == "--people") {
    return people(loadWorldFile(argv[3]), std::atoi(argv[2]), argc > 4 ? std::atol(argv[4]) : 2000);
  }
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: sim_bench WORLD.yaml [TICKS=20000] [CAMERA_TICKS=4000] "
                 "[FRAME.ppm [AT_TICK=0]]\n"
                 "       sim_bench --people N WORLD.yaml [TICKS=2000]  (N generated people)\n");
    return 2;
  }
  const WorldConfig world = loadWorldFile(argv[1]);
  const long ticks = argc > 2 ? std::atol(argv[2]) : 20000;
  const long cam_ticks = argc > 3 ? std::atol(argv[3]) : 4000;
  SimConfig cfg;
  if (argc > 4) dumpFrame(world, cfg, argc > 5 ? std::atol(argv[5]) : 0, argv[4]);
  const Result a = run(world, cfg, ticks, false);
  const Result b = run(world, cfg, cam_ticks, true);
  std::printf("| sim_bench %s | ticks | episodes | ticks/s | ticks/CPU-s |\n", world.name.c_str());
  std::printf("|---|---:|---:|---:|---:|\n");
  std::printf("| core, all sensors, no camera | %ld | %d | %.0f | %.0f |\n", ticks, a.episodes,
              a.ticks_per_s, a.ticks_per_cpu_s);
  std::printf("| core + camera %dx%d every tick | %ld | %d | %.0f | %.0f |\n", cfg.camera.width,
              cfg.camera.height, cam_ticks, b.episodes, b.ticks_per_s, b.ticks_per_cpu_s);
  return 0;
}
