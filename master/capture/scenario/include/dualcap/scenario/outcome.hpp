// The outcomes of the parametric analysis (Sec. 6.2, docs/MODEL.md §5), their reasons, the rules'
// thresholds and a run's verdict: what sweeps and the reproduction read. The rules themselves,
// applied to the signals of a run, are OutcomeMonitor (outcome_monitor.hpp).
#pragma once

#include <array>
#include <string>
#include <string_view>


namespace dualcap::scenario {

enum class Outcome {
  undecided,
  capture,         // green: the grasp holds (controller::confirm_grasp, the controller's own rule)
  base_collision,  // red: the target disc touches the base rectangle before capture
  escape,          // orange: an arm cannot reach or is singular, the target out of reach, or time out
};

const char* to_string(Outcome outcome);

// Why a verdict was given: a structured field (sweep.csv's reason_kind), never read from text.
enum class Reason {
  none,
  grasp_held,               // capture: both contacts held and the target at rest on the robot
  simultaneous_touch,       // capture by the earlier rule: both hands in contact in one step
  base_touched,             // base_collision
  arm_cannot_reach,         // escape: the tracking arm's confluence point is beyond its reach
  arm_singular,             // escape: |sin phi_2| of an arm below the threshold
  target_out_of_reach,      // escape: the target centre too far from the base
  end_time,                 // escape: nothing decided by the end time
};

const char* to_string(Reason reason);
// The inverse of to_string (sweep.csv back to a Reason); Reason::none for an unknown word.
Reason parse_reason(std::string_view text);

struct OutcomeRules {
  double end_time = 30.0;            // s; no capture by then -> escape
  double reach_limit = 0.6;          // m, target centre to base centre of mass (lab simulator)
  double singular_elbow_sine = 0.05; // |sin phi_2| below this -> the arm is singular
  void validate() const;             // throws std::invalid_argument naming the field
};

struct OutcomeVerdict {
  Outcome outcome = Outcome::undecided;
  Reason reason_kind = Reason::none;
  int arm = 0;          // 1 or 2 for arm_cannot_reach / arm_singular, else 0
  double time = 0.0;    // when it was decided
  double value = 0.0;   // the number that decided it (distance, |sin phi_2|, hold time, ...)
  std::string reason;   // for people: the fields above in words (formatted once, when decided)
};

}  // namespace dualcap::scenario
