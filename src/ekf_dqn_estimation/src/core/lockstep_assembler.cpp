#include "ekf_dqn_estimation/lockstep_assembler.h"

#include <iterator>
#include <sstream>

namespace ekf_dqn_estimation {

const char* inputName(Input input) {
  switch (input) {
    case kInitialPose:
      return "initialpose";
    case kGps:
      return "gps";
    case kImu:
      return "imu";
    case kOdom:
      return "wheel_odom";
    case kInputCount:
      break;
  }
  return "?";
}

TickInputs* LockstepAssembler::slot(Stamp stamp) {
  if (last_released_ && stamp <= *last_released_) {
    return nullptr;
  }
  TickInputs& t = ticks_[stamp];
  t.stamp = stamp;
  // A bounded buffer: a topic that never arrives must not grow memory without limit.
  while (ticks_.size() > max_pending_) {
    ticks_.erase(ticks_.begin());
  }
  const auto it = ticks_.find(stamp);
  return it == ticks_.end() ? nullptr : &it->second;
}

CommandAdd LockstepAssembler::addCommand(Stamp stamp, const Command& command) {
  if (last_released_ && stamp < *last_released_) {
    return CommandAdd::kStale;
  }
  if (!commands_.emplace(stamp, command).second) {
    ++duplicate_commands_total_;
    return CommandAdd::kDuplicate;
  }
  while (commands_.size() > max_pending_) {
    commands_.erase(commands_.begin());
  }
  return CommandAdd::kAdded;
}

bool LockstepAssembler::complete(const TickInputs& t) const {
  if (!t.has_manifest) {
    return false;
  }
  for (int i = 0; i < kInputCount; ++i) {
    if (t.expected[i] && !t.received[i]) {
      return false;
    }
  }
  return true;
}

bool LockstepAssembler::commandReady(const TickInputs& t) const {
  if (t.episode_tick == 0 || !last_released_) {
    return true;
  }
  return commands_.count(*last_released_) > 0;
}

std::optional<ReadyTick> LockstepAssembler::popReady() {
  int skipped = 0;
  int orphans = 0;
  int superseded = 0;
  while (!ticks_.empty()) {
    auto it = ticks_.begin();
    // mission/status is one FIFO topic published last in each tick, so once a later
    // manifest is in, an earlier stamp without one never gets it (e.g. a manual
    // initialpose at an arbitrary stamp): drop it rather than block every later tick.
    if (!it->second.has_manifest) {
      bool later_manifest = false;
      for (auto jt = std::next(it); jt != ticks_.end() && !later_manifest; ++jt) {
        later_manifest = jt->second.has_manifest;
      }
      if (later_manifest) {
        ticks_.erase(it);
        ++orphans;
        ++orphans_total_;
        continue;
      }
    }
    if (complete(it->second) && commandReady(it->second)) {
      ReadyTick r;
      r.inputs = std::move(it->second);
      r.skipped_ticks = skipped;
      r.orphans = orphans;
      r.superseded = superseded;
      if (r.inputs.episode_tick != 0) {
        if (last_released_) {
          r.command = commands_.at(*last_released_);
        } else {
          r.command_assumed = true;
        }
      }
      last_released_ = r.inputs.stamp;
      ticks_.erase(it);
      commands_.erase(commands_.begin(), commands_.lower_bound(*last_released_));
      return r;
    }
    // Before the first release a tick may be incomplete only because this node
    // subscribed in the middle of it; once a later tick is complete, drop it. After that,
    // never skip, with one exception: a complete tick 0 of an episode (the simulator
    // was reset) supersedes every older incomplete tick, whose missing input will never
    // come (e.g. a command that reached the simulator but not this node).
    if (last_released_) {
      auto restart = std::next(it);
      while (restart != ticks_.end() &&
             !(restart->second.episode_tick == 0 && complete(restart->second))) {
        ++restart;
      }
      if (restart == ticks_.end()) {
        return std::nullopt;
      }
      const auto dropped = static_cast<int>(std::distance(ticks_.begin(), restart));
      ticks_.erase(ticks_.begin(), restart);
      superseded += dropped;
      superseded_total_ += static_cast<std::size_t>(dropped);
      continue;
    }
    bool later_complete = false;
    for (auto jt = std::next(it); jt != ticks_.end(); ++jt) {
      later_complete = later_complete || complete(jt->second);
    }
    if (!later_complete) {
      return std::nullopt;
    }
    ticks_.erase(it);
    ++skipped;
    ++skipped_total_;
  }
  return std::nullopt;
}

std::string LockstepAssembler::describeWaiting() const {
  if (ticks_.empty()) {
    return "no pending tick";
  }
  const TickInputs& t = ticks_.begin()->second;
  std::ostringstream os;
  os << "tick stamped " << stampToSeconds(t.stamp) << " s waits for:";
  if (!t.has_manifest) {
    os << " mission/status";
  }
  for (int i = 0; i < kInputCount; ++i) {
    if (t.expected[i] && !t.received[i]) {
      os << ' ' << inputName(static_cast<Input>(i));
    }
  }
  if (t.has_manifest && !commandReady(t)) {
    os << " cmd_vel stamped " << stampToSeconds(*last_released_) << " s";
  }
  return os.str();
}

void LockstepAssembler::clear() {
  ticks_.clear();
  commands_.clear();
  last_released_.reset();
}

}  // namespace ekf_dqn_estimation
