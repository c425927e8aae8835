// Capture sequence by repeated impact (Sec. 4.2, steps 1-6; docs/MODEL.md §4, §5.4).
//
// The flags are sampled once per communication step. While one hand is in contact both hands
// hold (3). When the last contact ends, the arm that did not make it tracks the target path
// (2, 4) while the arm that just hit holds. When both hands touch, the hands close in on the
// target (grasp) until confirm_grasp() says it holds (5, 6: captured); a contact that opens
// first ends the grasp and the impacts go on. If both contacts end in the same step, the arm
// the target moves towards tracks: it is the one ahead of the target, as the arm that did not
// hit last is after a single impact.
#include "dualcap/controller/capture_sequence.hpp"

namespace dualcap::controller {

const SequenceState& CaptureSequence::update(const SequenceInputs& in) {
  const std::array<bool, 2>& now = in.in_contact;
  for (int k = 0; k < 2; ++k) {
    const auto arm = static_cast<std::size_t>(k);
    if (now[arm] && !state_.was_in_contact[arm]) ++state_.impacts[arm];
    if (!now[arm] && state_.was_in_contact[arm]) state_.last_contact_arm = k;
  }
  const bool both_ended = !now[0] && !now[1] && state_.was_in_contact[0] && state_.was_in_contact[1];
  state_.was_in_contact = now;

  if (state_.phase == Phase::captured) return state_;  // terminal

  const bool both = now[0] && now[1];
  const bool grasping = state_.phase == Phase::grasp;
  if (confirm_grasp(grasp_, state_.grasp, in.time, both, in.relative)) {
    state_.phase = Phase::captured;
    state_.tracking_arm = -1;
    return state_;
  }
  if (grasping && !both) ++state_.failed_grasps;
  if (both) {
    state_.phase = Phase::grasp;
    state_.tracking_arm = -1;
  } else if (now[0] || now[1]) {
    state_.phase = Phase::contact;
    state_.tracking_arm = -1;
  } else if (both_ended) {
    state_.phase = Phase::tracking;
    state_.tracking_arm = in.arm_ahead == 1 ? 1 : 0;
  } else if (state_.phase == Phase::contact && state_.last_contact_arm >= 0) {
    state_.phase = Phase::tracking;
    state_.tracking_arm = 1 - state_.last_contact_arm;
  }
  // approach and tracking persist until a contact.
  return state_;
}

}  // namespace dualcap::controller
