// Capture sequence by repeated impact (Sec. 4.2, steps 1-6; docs/MODEL.md §4).
//
// The flags are sampled once per communication step, so "simultaneous" means "in contact in the
// same step": both flags set in one update is capture (6), including a simultaneous first touch.
// While one hand is in contact both hands hold (3). When the last contact ends, the arm that did
// not make it tracks the target path (2, 4) while the arm that just hit holds.
#include "dualcap/controller/capture_sequence.hpp"

namespace dualcap::controller {

const SequenceState& CaptureSequence::update(bool arm1_in_contact, bool arm2_in_contact) {
  const std::array<bool, 2> now{arm1_in_contact, arm2_in_contact};
  for (int k = 0; k < 2; ++k) {
    const auto arm = static_cast<std::size_t>(k);
    if (now[arm] && !state_.was_in_contact[arm]) ++state_.impacts[arm];
    if (!now[arm] && state_.was_in_contact[arm]) state_.last_contact_arm = k;
  }
  state_.was_in_contact = now;

  if (state_.phase == Phase::captured) return state_;  // terminal

  if (now[0] && now[1]) {
    state_.phase = Phase::captured;
    state_.tracking_arm = -1;
  } else if (now[0] || now[1]) {
    state_.phase = Phase::contact;
    state_.tracking_arm = -1;
  } else if (state_.phase == Phase::contact && state_.last_contact_arm >= 0) {
    state_.phase = Phase::tracking;
    state_.tracking_arm = 1 - state_.last_contact_arm;
  }
  // approach and tracking persist until a contact.
  return state_;
}

}  // namespace dualcap::controller
