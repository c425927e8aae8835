// Capture sequence by repeated impact (Sec. 4.2, docs/MODEL.md §4): discrete state, copyable.
#pragma once

#include <array>

#include "dualcap/controller/grasp.hpp"

namespace dualcap::controller {

enum class Phase : int {
  approach = 0,  // (1) both hands close in at +-V_h
  contact = 1,   // (3) an impact is under way: both hands hold still
  tracking = 2,  // (2, 4) the arm that did not hit last tracks the target path; the other holds
  captured = 3,  // (5, 6) the grasp holds (or, by the earlier rule, both hands touch): terminal
  grasp = 4,     // both hands touch: they close in on the target until the grasp holds or opens
};

// When a touch is an impact, and when that impact is over (docs/MODEL.md §4, "Impacts").
struct ImpactParameters {
  // s. An impact that has lasted this long is over even if the overlap remains: the target then
  // rests against the hand and the sequence goes on. One impact against an effective mass up to
  // the target's lasts at most pi sqrt(m_t / k) = 0.197 s (3.55 kg, 900 N/m; the damper only
  // shortens it); 0.25 s keeps the grasp's hold-time margin. 0: an impact lasts while the overlap
  // does (the earlier reading).
  double longest_impact = 0.25;
  // s. A contact that reopens within this time of its end is the same impact: the flag of a
  // target resting at the touching distance chatters from step to step. A pair separating at the
  // grasp's "at rest" speed (10 mm/s) opens 0.1 mm in 10 ms; below that they are touching, not
  // bouncing. The tracking arm starts this long after the contact ends. 0: every rising edge.
  double release_time = 0.01;
  void validate() const;  // throws dualcap::FieldError naming the field
};

// One hand's touch, debounced (ImpactParameters).
struct TouchState {
  bool touching = false;     // in contact, or opened less than release_time ago
  bool impact_over = false;  // touching for longer than longest_impact: resting, not impacting
  double since = 0.0;        // s, start of the touch
  double open_since = -1.0;  // s, when the overlap last opened during the touch (-1: closed)
  bool operator==(const TouchState&) const = default;
};

struct SequenceState {
  Phase phase = Phase::approach;
  int tracking_arm = -1;      // 0 or 1 while tracking, else -1
  int last_contact_arm = -1;  // arm whose impact ended most recently (-1: none yet)
  std::array<TouchState, 2> touch{};
  std::array<int, 2> impacts{0, 0};  // impacts per arm, once per debounced touch
  GraspState grasp;
  int failed_grasps = 0;  // grasps that opened before they held
  bool operator==(const SequenceState&) const = default;
};

// What the sequence reads at one communication point.
struct SequenceInputs {
  double time = 0.0;
  std::array<bool, 2> in_contact{false, false};
  RelativeMotion relative;  // the target on the robot (grasp confirmation)
  // The arm the target moves towards: it tracks next when both impacts end in the same step.
  int arm_ahead = 0;
};

class CaptureSequence {
 public:
  explicit CaptureSequence(const GraspParameters& grasp = {}, const ImpactParameters& impact = {})
      : grasp_(grasp), impact_(impact) {}
  const SequenceState& state() const { return state_; }
  void set_state(const SequenceState& s) { state_ = s; }
  // Advances on the contact flags of one communication step and returns the new state.
  const SequenceState& update(const SequenceInputs& in);

 private:
  // Debounces arm k's flag; true when its impact ended at this point.
  bool update_touch(int arm, bool in_contact, double time);

  GraspParameters grasp_;
  ImpactParameters impact_;
  SequenceState state_;
};

}  // namespace dualcap::controller
