// When to cut the motors: brake on p(person near) >= threshold, release only after
// `clear_frames` clear frames in a row, and brake when frames stop coming or cannot be
// classified (fail-safe). Until the first frame it brakes too; that first frame, if clear,
// releases at once. Time is the stamps' time (sim time in the stack).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace ekf_dqn_safety {

struct BrakingConfig {
  double threshold = 0.5;
  int clear_frames = 2;
  double camera_timeout = 1.0;  // s between the last good frame and a command
};

struct Decision {
  bool braking = true;
  std::string reason;
};

class BrakingPolicy {
 public:
  explicit BrakingPolicy(BrakingConfig c);
  Decision onFrame(double stamp, double p_near);
  Decision onBadFrame(double stamp, const std::string& why);
  // A frame that was due (listed for this tick) never came.
  Decision onMissingFrame(double stamp);
  // What a command stamped `stamp` gets; brakes when the last good frame is too old.
  Decision forCommand(double stamp);
  const Decision& current() const { return current_; }
  void reset();

 private:
  void brake(const std::string& why);
  BrakingConfig cfg_;
  Decision current_;
  std::string cause_;  // what started the current brake
  int clear_run_ = 0;
  bool starting_ = true;  // no frame yet since construction or reset()
  std::optional<double> last_good_frame_;
};

}  // namespace ekf_dqn_safety
