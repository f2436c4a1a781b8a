#include "ekf_dqn_safety/braking_policy.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ekf_dqn_safety {

BrakingPolicy::BrakingPolicy(BrakingConfig c) : cfg_(c) {
  if (!(cfg_.threshold > 0 && cfg_.threshold <= 1))
    throw std::invalid_argument("threshold must be in (0, 1]");
  if (cfg_.clear_frames < 1) throw std::invalid_argument("clear_frames must be >= 1");
  if (!(cfg_.camera_timeout > 0) || !std::isfinite(cfg_.camera_timeout))
    throw std::invalid_argument("camera_timeout must be a finite number > 0");
  reset();
}

void BrakingPolicy::reset() {
  current_ = {true, "no frame yet"};
  cause_ = current_.reason;
  clear_run_ = 0;
  // Before the first frame there is no person to wait out: one clear frame releases.
  starting_ = true;
  last_good_frame_.reset();
}

void BrakingPolicy::brake(const std::string& why) {
  starting_ = false;
  current_ = {true, why};
  cause_ = why;
  clear_run_ = 0;
}

Decision BrakingPolicy::onFrame(double stamp, double p_near) {
  last_good_frame_ = stamp;
  const bool first = starting_;
  starting_ = false;
  if (!std::isfinite(p_near) || p_near >= cfg_.threshold) {
    brake(std::isfinite(p_near) ? "person near" : "classifier gave no number");
    return current_;
  }
  if (!current_.braking) {
    current_.reason = "clear";
    return current_;
  }
  if (first || ++clear_run_ >= cfg_.clear_frames) {
    current_ = {false, "released"};
  } else {
    current_.reason = "clearing " + std::to_string(clear_run_) + "/" +
                      std::to_string(cfg_.clear_frames) + " after " + cause_;
  }
  return current_;
}

Decision BrakingPolicy::onBadFrame(double, const std::string& why) {
  brake("bad frame: " + why);
  return current_;
}

Decision BrakingPolicy::onMissingFrame(double) {
  brake("frame of this tick missing");
  return current_;
}

Decision BrakingPolicy::forCommand(double stamp) {
  if (!last_good_frame_) return current_;
  const double age = stamp - *last_good_frame_;
  if (age > cfg_.camera_timeout) {
    char why[64];
    std::snprintf(why, sizeof why, "no frame for %.2f s", age);
    brake(why);
  }
  return current_;
}

}  // namespace ekf_dqn_safety
