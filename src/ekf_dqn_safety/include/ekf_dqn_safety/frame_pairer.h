// Pairs an RGB and a depth image by exact stamp (the simulator and RGB-D drivers stamp
// both halves of a frame alike). Unpaired halves older than a completed pair are dropped.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <utility>

namespace ekf_dqn_safety {

template <typename Rgb, typename Depth>
class FramePairer {
 public:
  explicit FramePairer(std::size_t max_pending = 16) : max_pending_(max_pending) {}

  std::optional<std::pair<Rgb, Depth>> addRgb(std::int64_t stamp, const Rgb& rgb) {
    return add(stamp, rgb, rgbs_, depths_,
               [](const Rgb& r, const Depth& d) { return std::make_pair(r, d); });
  }
  std::optional<std::pair<Rgb, Depth>> addDepth(std::int64_t stamp, const Depth& depth) {
    return add(stamp, depth, depths_, rgbs_,
               [](const Depth& d, const Rgb& r) { return std::make_pair(r, d); });
  }
  std::size_t dropped() const { return dropped_; }

 private:
  template <typename Mine, typename Other, typename Make>
  std::optional<std::pair<Rgb, Depth>> add(std::int64_t stamp, const Mine& m,
                                           std::map<std::int64_t, Mine>& mine,
                                           std::map<std::int64_t, Other>& other, Make make) {
    auto hit = other.find(stamp);
    if (hit == other.end()) {
      mine[stamp] = m;
      while (mine.size() > max_pending_) mine.erase(mine.begin()), ++dropped_;
      return std::nullopt;
    }
    auto pair = make(m, hit->second);
    dropped_ += std::distance(other.begin(), hit);
    other.erase(other.begin(), std::next(hit));
    const auto stale = mine.lower_bound(stamp);
    dropped_ += std::distance(mine.begin(), stale);
    mine.erase(mine.begin(), stale);
    return pair;
  }
  std::size_t max_pending_;
  std::size_t dropped_ = 0;
  std::map<std::int64_t, Rgb> rgbs_;
  std::map<std::int64_t, Depth> depths_;
};

}  // namespace ekf_dqn_safety
