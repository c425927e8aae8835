// Capture sequence by repeated impact (Sec. 4.2, docs/MODEL.md §4): discrete state, copyable.
#pragma once

#include <array>

namespace dualcap::controller {

enum class Phase : int {
  approach = 0,  // (1) both hands close in at +-V_h
  contact = 1,   // (3) a hand touches: both hands hold still
  tracking = 2,  // (2, 4) the arm that did not hit last tracks the target path; the other holds
  captured = 3,  // (6) both hands in contact at once: terminal
};

struct SequenceState {
  Phase phase = Phase::approach;
  int tracking_arm = -1;      // 0 or 1 while tracking, else -1
  int last_contact_arm = -1;  // arm whose contact ended most recently (-1: none yet)
  std::array<bool, 2> was_in_contact{false, false};
  std::array<int, 2> impacts{0, 0};  // rising edges of contact per arm
  bool operator==(const SequenceState&) const = default;
};

class CaptureSequence {
 public:
  const SequenceState& state() const { return state_; }
  void set_state(const SequenceState& s) { state_ = s; }
  // Advances on the contact flags of one communication step and returns the new state.
  const SequenceState& update(bool arm1_in_contact, bool arm2_in_contact);

 private:
  SequenceState state_;
};

}  // namespace dualcap::controller
