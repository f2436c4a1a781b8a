// Collects the inputs of each lockstep tick by stamp and releases complete ticks in
// order (docs/architecture.md: manifest + every listed sensor + the command of t_{k-1}).
// ROS-free so the protocol logic is unit-tested without a roscore.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include <mrpt/math/TPose3D.h>
#include <mrpt/poses/CPosePDFGaussian.h>

#include "ekf_dqn_estimation/ekf_core.h"

namespace ekf_dqn_estimation {

// Order in which a tick's inputs are applied, independent of arrival order.
enum Input { kInitialPose = 0, kGps, kImu, kOdom, kInputCount };
const char* inputName(Input input);

struct TickInputs {
  Stamp stamp = 0;
  bool has_manifest = false;
  std::uint32_t episode = 0;       // MissionStatus.episode
  std::uint32_t episode_tick = 0;  // MissionStatus.tick
  std::array<bool, kInputCount> expected{};
  std::array<bool, kInputCount> received{};
  // Empty while received: the message came but could not be converted (counted there).
  std::optional<mrpt::poses::CPosePDFGaussian> initial_pose;
  std::optional<GpsMeasurement> gps;
  std::optional<ImuMeasurement> imu;
  std::optional<OdomTwistMeasurement> odom;
  std::optional<mrpt::math::TPose3D> odom_pose;  // odom -> base_link, for map -> odom
};

struct ReadyTick {
  TickInputs inputs;
  Command command;               // applied over [t_{k-1}, t_k]
  bool command_assumed = false;  // no previous tick known: zero command assumed
  int skipped_ticks = 0;         // incomplete ticks dropped before the first release
  int orphans = 0;               // stamps that never got a manifest, dropped
  // Incomplete ticks dropped because a later, complete tick 0 of an episode (a reset)
  // superseded them: their missing input will never come (e.g. the learner died after
  // its command reached the simulator but before it reached this node).
  int superseded = 0;
};

enum class CommandAdd {
  kAdded,
  kStale,      // for a tick before the last released one
  kDuplicate,  // a command for this stamp is already held: the first one is kept
};

class LockstepAssembler {
 public:
  explicit LockstepAssembler(std::size_t max_pending = 1000) : max_pending_(max_pending) {}

  // nullptr when the stamp is not newer than the last released tick.
  TickInputs* slot(Stamp stamp);
  // The first command of a stamp is kept, as the simulator does.
  CommandAdd addCommand(Stamp stamp, const Command& command);
  // The next tick in stamp order once it is complete.
  std::optional<ReadyTick> popReady();

  std::optional<Stamp> lastReleased() const { return last_released_; }
  std::size_t pendingTicks() const { return ticks_.size(); }
  std::size_t skippedTotal() const { return skipped_total_; }
  std::size_t orphansTotal() const { return orphans_total_; }
  std::size_t supersededTotal() const { return superseded_total_; }
  std::size_t duplicateCommandsTotal() const { return duplicate_commands_total_; }
  // What the oldest pending tick still waits for, for stall warnings.
  std::string describeWaiting() const;
  void clear();

 private:
  bool complete(const TickInputs& t) const;
  bool commandReady(const TickInputs& t) const;

  std::size_t max_pending_;
  std::map<Stamp, TickInputs> ticks_;
  std::map<Stamp, Command> commands_;
  std::optional<Stamp> last_released_;
  std::size_t skipped_total_ = 0;
  std::size_t orphans_total_ = 0;
  std::size_t superseded_total_ = 0;
  std::size_t duplicate_commands_total_ = 0;
};

}  // namespace ekf_dqn_estimation
