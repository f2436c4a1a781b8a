#include "ekf_dqn_estimation/time_guard.h"

namespace ekf_dqn_estimation {

bool TimeGuard::clockJumpedBack(Stamp now) {
  if (now <= 0) {
    return false;
  }
  const bool jumped = now_ > 0 && now_ - now > jump_back_tolerance_;
  if (jumped) {
    last_jump_ = now_ - now;
  }
  // A small step back within the tolerance is not a reset, and must not lower the
  // reference either, or repeated small steps would add up unnoticed.
  if (jumped || now > now_) {
    now_ = now;
  }
  return jumped;
}

}  // namespace ekf_dqn_estimation
