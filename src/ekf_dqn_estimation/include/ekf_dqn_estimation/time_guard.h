// Message time against the clock in event mode: a message stamped ahead of the clock by
// more than a tolerance is rejected (it would move the filter time past every later
// message), and a clock that steps back (a bag replayed in a loop) asks for a reset.
// ROS-free: the node passes the clock's reading.
#pragma once

#include "ekf_dqn_estimation/ekf_core.h"

namespace ekf_dqn_estimation {

class TimeGuard {
 public:
  TimeGuard(double future_tolerance = 1.0, double jump_back_tolerance = 0.5)
      : future_tolerance_(secondsToStamp(future_tolerance)),
        jump_back_tolerance_(secondsToStamp(jump_back_tolerance)) {}

  // The clock's current reading; true when it went back by more than the tolerance since
  // the previous one. 0 means the clock is not known yet (sim time before /clock).
  bool clockJumpedBack(Stamp now);
  // Stamped further ahead of the last clock reading than the tolerance; never while the
  // clock is unknown.
  bool future(Stamp stamp) const { return now_ > 0 && stamp - now_ > future_tolerance_; }
  // Size of the last jump back, s.
  double lastJumpSeconds() const { return stampToSeconds(last_jump_); }

 private:
  Stamp future_tolerance_;
  Stamp jump_back_tolerance_;
  Stamp now_ = 0;
  Stamp last_jump_ = 0;
};

}  // namespace ekf_dqn_estimation
