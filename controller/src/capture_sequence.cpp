// Capture sequence by repeated impact (Sec. 4.2, steps 1-6; docs/MODEL.md §4, §5.4).
//
// The flags are sampled once per communication step and debounced per hand (ImpactParameters):
// a touch begins on a rising flag (one impact), a flag that reopens within release_time belongs
// to the same touch, and a touch that outlasts the longest possible impact has become a resting
// contact whose impact is over. While an impact is under way both hands hold (3). When it is
// over, the arm that did not make it tracks the target path (2, 4) while the arm that just hit
// holds; with a hand resting on the target the other one tracks. When both hands touch, they
// close in on the target (grasp) until confirm_grasp() says it holds (5, 6: captured); a contact
// that opens first ends the grasp and the impacts go on. If both impacts end at the same point,
// the arm the target moves towards tracks: it is the one ahead of the target, as the arm that
// did not hit last is after a single impact.
#include "dualcap/controller/capture_sequence.hpp"

#include "dualcap/field_checks.hpp"

namespace dualcap::controller {

namespace {
// Times of communication points carry round-off: 1e-9 s of slack on the durations.
constexpr double kTimeSlack = 1e-9;
}  // namespace

void ImpactParameters::validate() const {
  using namespace checks;
  require_non_negative("impact.", "longest_impact", longest_impact);
  require_non_negative("impact.", "release_time", release_time);
}

bool CaptureSequence::update_touch(int arm, bool in_contact, double time) {
  const auto k = static_cast<std::size_t>(arm);
  TouchState& s = state_.touch[k];
  bool ended = false;
  if (in_contact) {
    if (!s.touching) {
      s = {.touching = true, .impact_over = false, .since = time, .open_since = -1.0};
      ++state_.impacts[k];
    }
    s.open_since = -1.0;
  } else if (s.touching) {
    if (s.open_since < 0.0) s.open_since = time;
    if (time - s.open_since >= impact_.release_time - kTimeSlack) {
      ended = !s.impact_over;
      s.touching = false;
    }
  }
  if (s.touching && !s.impact_over && impact_.longest_impact > 0.0 &&
      time - s.since >= impact_.longest_impact - kTimeSlack) {
    s.impact_over = true;  // a resting contact: the impact is over, the overlap may stay
    ended = true;
  }
  return ended;
}

const SequenceState& CaptureSequence::update(const SequenceInputs& in) {
  const std::array<bool, 2>& now = in.in_contact;
  const std::array<bool, 2> ended{update_touch(0, now[0], in.time), update_touch(1, now[1], in.time)};
  for (int k = 0; k < 2; ++k) {
    if (ended[static_cast<std::size_t>(k)]) state_.last_contact_arm = k;
  }

  if (state_.phase == Phase::captured) return state_;  // terminal

  const bool both = now[0] && now[1];
  const bool grasping = state_.phase == Phase::grasp;
  if (confirm_grasp(grasp_, state_.grasp, in.time, both, in.relative)) {
    state_.phase = Phase::captured;
    state_.tracking_arm = -1;
    return state_;
  }
  if (grasping && !both) ++state_.failed_grasps;

  // An impact is under way while a touch has not outlasted longest_impact, or while its overlap
  // has opened and not yet been released.
  const auto holding_for = [&](std::size_t k) {
    const TouchState& t = state_.touch[k];
    return t.touching && (!t.impact_over || t.open_since >= 0.0);
  };
  const bool was_hit = state_.phase == Phase::contact || grasping;
  if (both) {
    state_.phase = Phase::grasp;
    state_.tracking_arm = -1;
  } else if (holding_for(0) || holding_for(1)) {
    state_.phase = Phase::contact;
    state_.tracking_arm = -1;
  } else if (ended[0] && ended[1]) {
    state_.phase = Phase::tracking;
    state_.tracking_arm = in.arm_ahead == 1 ? 1 : 0;
  } else if (was_hit && state_.last_contact_arm >= 0) {
    state_.phase = Phase::tracking;
    const bool resting0 = state_.touch[0].touching, resting1 = state_.touch[1].touching;
    // A hand resting on the target holds it; the free one tracks.
    state_.tracking_arm = resting0 != resting1 ? (resting0 ? 1 : 0) : 1 - state_.last_contact_arm;
  }
  // approach and tracking persist until a contact.
  return state_;
}

}  // namespace dualcap::controller
