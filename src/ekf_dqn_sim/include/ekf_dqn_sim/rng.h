// Independent, reproducible random streams: one per sensor per episode, so
// switching one sensor on or off never changes the numbers another one draws.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace ekf_dqn_sim {

inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

inline uint64_t streamSeed(uint64_t seed, const std::string& stream, uint64_t extra = 0) {
  uint64_t h = 0xCBF29CE484222325ULL;  // FNV-1a of the stream name
  for (unsigned char c : stream) h = (h ^ c) * 0x100000001B3ULL;
  return splitmix64(splitmix64(seed) ^ h ^ splitmix64(extra + 0x51ED270B27A9D1F3ULL));
}

using Rng = std::mt19937_64;

inline double gauss(Rng& rng, double sigma) {
  if (sigma <= 0.0) return 0.0;
  return std::normal_distribution<double>(0.0, sigma)(rng);
}

inline bool chance(Rng& rng, double p) {
  if (p <= 0.0) return false;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p;
}

}  // namespace ekf_dqn_sim
