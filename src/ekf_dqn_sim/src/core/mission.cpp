#include "ekf_dqn_sim/mission.h"

#include <cmath>

namespace ekf_dqn_sim {

Mission::Mission(std::vector<TargetSpec> targets, uint32_t max_steps)
    : targets_(std::move(targets)), max_steps_(max_steps) {}

double Mission::distanceTo(size_t target, const Vec2& p) const {
  if (target >= targets_.size()) return 0.0;
  return std::hypot(p.x - targets_[target].center.x, p.y - targets_[target].center.y);
}

void Mission::reset(const Vec2& robot) {
  s_ = MissionState{};
  s_.num_targets = static_cast<uint8_t>(targets_.size());
  s_.distance_to_target = distanceTo(0, robot);
}

void Mission::beginTick() {
  tick_target_ = s_.next_target;
  tick_start_distance_ = s_.distance_to_target;
  s_.target_reached = false;
}

bool Mission::checkTarget(const Vec2& robot) {
  if (s_.done || s_.next_target >= targets_.size()) return s_.done;
  if (distanceTo(s_.next_target, robot) <= targets_[s_.next_target].radius) {
    s_.target_reached = true;
    ++s_.next_target;
    ++s_.targets_reached;
    if (s_.next_target == targets_.size()) {
      s_.done = true;
      s_.termination = Termination::kSuccess;
      s_.reason = "all " + std::to_string(targets_.size()) + " targets reached";
    }
  }
  return s_.done;
}

void Mission::collide(bool person, const std::string& what) {
  if (s_.done) return;
  s_.done = true;
  if (person) {
    s_.hit_person = true;
    s_.termination = Termination::kPerson;
    s_.reason = "hit person " + what;
  } else {
    s_.collided = true;
    s_.termination = Termination::kCollision;
    s_.reason = "collision with " + what;
  }
}

void Mission::collidePerson(const std::string& who, double speed_toward) {
  if (s_.done) return;
  collide(true, who);
  s_.contact_speed = speed_toward;
  s_.robot_caused_contact = speed_toward > kRobotCausedSpeed;
}

void Mission::observeSeparation(double separation) {
  if (s_.min_person_separation < 0.0 || separation < s_.min_person_separation)
    s_.min_person_separation = separation;
}

void Mission::endTick(const Vec2& robot) {
  ++s_.tick;
  // Eq. 10 is measured against the target that was active when the tick
  // started, so the tick that reaches a target still earns its last approach.
  s_.progress = tick_start_distance_ - distanceTo(tick_target_, robot);
  s_.distance_to_target = distanceTo(s_.next_target, robot);
  if (!s_.done && s_.tick >= max_steps_) {
    s_.done = true;
    s_.termination = Termination::kTimeout;
    s_.reason = "timeout after " + std::to_string(max_steps_) + " ticks";
  }
}

}  // namespace ekf_dqn_sim
