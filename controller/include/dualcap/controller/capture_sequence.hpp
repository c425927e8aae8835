// Capture sequence by repeated impact (Sec. 4.2, docs/MODEL.md §4): discrete state, copyable.
#pragma once

#include <array>

#include "dualcap/controller/grasp.hpp"

namespace dualcap::controller {

enum class Phase : int {
  approach = 0,  // (1) both hands close in at +-V_h
  contact = 1,   // (3) a hand touches: both hands hold still
  tracking = 2,  // (2, 4) the arm that did not hit last tracks the target path; the other holds
  captured = 3,  // (5, 6) the grasp holds (or, by the earlier rule, both hands touch): terminal
  grasp = 4,     // both hands touch: they close in on the target until the grasp holds or opens
};

struct SequenceState {
  Phase phase = Phase::approach;
  int tracking_arm = -1;      // 0 or 1 while tracking, else -1
  int last_contact_arm = -1;  // arm whose contact ended most recently (-1: none yet)
  std::array<bool, 2> was_in_contact{false, false};
  std::array<int, 2> impacts{0, 0};  // rising edges of contact per arm
  GraspState grasp;
  int failed_grasps = 0;  // grasps that opened before they held
  bool operator==(const SequenceState&) const = default;
};

// What the sequence reads at one communication point.
struct SequenceInputs {
  double time = 0.0;
  std::array<bool, 2> in_contact{false, false};
  RelativeMotion relative;  // the target on the robot (grasp confirmation)
  // The arm the target moves towards: it tracks next when both contacts end in the same step.
  int arm_ahead = 0;
};

class CaptureSequence {
 public:
  explicit CaptureSequence(const GraspParameters& grasp = {}) : grasp_(grasp) {}
  const SequenceState& state() const { return state_; }
  void set_state(const SequenceState& s) { state_ = s; }
  // Advances on the contact flags of one communication step and returns the new state.
  const SequenceState& update(const SequenceInputs& in);

 private:
  GraspParameters grasp_;
  SequenceState state_;
};

}  // namespace dualcap::controller
