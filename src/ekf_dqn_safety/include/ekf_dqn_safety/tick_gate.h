// Lockstep ordering for the safety node: the command of tick k is decided only once the
// tick's manifest has come and, when it lists the camera, the frame of tick k has been
// classified, so the gated command is a function of inputs stamped <= t_k. A command
// that waits longer than `frame_wait` (wall seconds) is released as "frame missing".
#pragma once

#include <cstdint>
#include <map>
#include <vector>

namespace ekf_dqn_safety {

using StampNs = std::int64_t;

template <typename Command>
class TickGate {
 public:
  struct Released {
    StampNs stamp;
    Command command;
    bool frame_missing;     // the manifest listed the camera, its frame never came
    bool manifest_missing;  // no manifest for this stamp within the wait
    bool sonar_missing;     // the manifest listed the sonar, its scan never came
  };

  explicit TickGate(double frame_wait) : frame_wait_(frame_wait) {}

  // `lists_sonar`: the node waits for the tick's sonar scan too (when it uses the sonar).
  void onManifest(StampNs stamp, bool lists_camera, bool lists_sonar = false) {
    if (stamp <= last_released_) return;
    ticks_[stamp].manifest = true;
    ticks_[stamp].camera_due = lists_camera;
    ticks_[stamp].sonar_due = lists_sonar;
  }
  void onSonarDone(StampNs stamp) {
    if (stamp > last_released_) ticks_[stamp].sonar_done = true;
  }
  void onFrameDone(StampNs stamp) {
    if (stamp > last_released_) ticks_[stamp].frame_done = true;
  }
  // False for a stamp already decided (a late duplicate): the first command is kept.
  bool addCommand(StampNs stamp, const Command& c, double wall_now) {
    if (stamp <= last_released_) return false;
    Tick& t = ticks_[stamp];
    if (t.has_command) return false;
    t.has_command = true;
    t.command = c;
    t.since = wall_now;
    return true;
  }

  // Commands that can be decided now, oldest first.
  std::vector<Released> release(double wall_now) {
    std::vector<Released> out;
    for (auto it = ticks_.begin(); it != ticks_.end();) {
      const Tick& t = it->second;
      if (!t.has_command) {
        ++it;
        continue;
      }
      const bool frame_ok = !t.camera_due || t.frame_done;
      const bool sonar_ok = !t.sonar_due || t.sonar_done;
      const bool ready = t.manifest && frame_ok && sonar_ok;
      const bool expired = wall_now - t.since > frame_wait_;
      if (!ready && !expired) break;  // later commands wait behind it, in order
      out.push_back(
          {it->first, t.command, t.manifest && !frame_ok, !t.manifest, t.manifest && !sonar_ok});
      last_released_ = it->first;
      it = ticks_.erase(ticks_.begin(), std::next(it));
    }
    return out;
  }
  // A new episode restarts nothing here: the simulator's stamps only grow.
  std::size_t pending() const { return ticks_.size(); }

 private:
  struct Tick {
    bool manifest = false, camera_due = false, frame_done = false, has_command = false;
    bool sonar_due = false, sonar_done = false;
    Command command{};
    double since = 0;
  };
  double frame_wait_;
  StampNs last_released_ = -1;
  std::map<StampNs, Tick> ticks_;
};

}  // namespace ekf_dqn_safety
