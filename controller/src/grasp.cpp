#include "dualcap/controller/grasp.hpp"

#include <cmath>

#include "dualcap/field_checks.hpp"

namespace dualcap::controller {

void GraspParameters::validate() const {
  using namespace checks;
  if (rule != CaptureRule::simultaneous_touch && rule != CaptureRule::held_grasp) {
    reject("grasp.", "rule", "0 (simultaneous touch) or 1 (held grasp)", static_cast<double>(rule));
  }
  if (frame != GraspFrame::target && frame != GraspFrame::robot) {
    reject("grasp.", "frame", "0 (the target) or 1 (the robot)", static_cast<double>(frame));
  }
  require_non_negative("grasp.", "hold_time", hold_time);
  require_non_negative("grasp.", "squeeze_speed", squeeze_speed);
  require_positive("grasp.", "max_relative_speed", max_relative_speed);
  require_positive("grasp.", "max_relative_spin", max_relative_spin);
}

RelativeMotion relative_motion(const BodyState2& base, const BodyState2& target) {
  const Vec2 carried = base.velocity + cross(base.angular_velocity, Vec2(target.position - base.position));
  return {(target.velocity - carried).norm(), target.angular_velocity - base.angular_velocity};
}

bool confirm_grasp(const GraspParameters& params, GraspState& state, double time,
                   bool both_in_contact, const RelativeMotion& relative) {
  if (state.confirmed) return true;
  if (!both_in_contact) {
    state.holding = false;
    return false;
  }
  if (params.rule == CaptureRule::simultaneous_touch) {
    state.confirmed = true;
    return true;
  }
  if (!state.holding) {
    state.holding = true;
    state.since = time;
  }
  // Times of communication points carry round-off: 1e-9 s of slack on the hold.
  const bool long_enough = time - state.since >= params.hold_time - 1e-9;
  const bool at_rest = relative.speed <= params.max_relative_speed &&
                       std::abs(relative.spin) <= params.max_relative_spin;
  state.confirmed = long_enough && at_rest;
  return state.confirmed;
}

}  // namespace dualcap::controller
