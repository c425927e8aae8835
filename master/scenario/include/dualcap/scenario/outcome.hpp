// The outcome rules of the parametric analysis (Sec. 6.2, docs/MODEL.md §5), implemented once and
// applied identically to single cases and to sweeps, whatever path produced the signals.
#pragma once

#include <array>
#include <string>

#include "dualcap/planar.hpp"

namespace dualcap::scenario {

enum class Outcome {
  undecided,
  capture,         // green: both hands in contact in the same communication step
  base_collision,  // red: the target disc touches the base rectangle before capture
  escape,          // orange: an arm singular, the target out of reach, or no capture by the end
};

const char* to_string(Outcome outcome);

struct OutcomeRules {
  double end_time = 30.0;            // s; no capture by then -> escape
  double reach_limit = 0.6;          // m, target centre to base centre of mass (lab simulator)
  double singular_elbow_sine = 0.05; // |sin phi_2| below this -> the arm is singular
  void validate() const;             // throws std::invalid_argument naming the field
};

// The signals the rules read at one communication point.
struct OutcomeSignals {
  double time = 0.0;
  std::array<bool, 2> in_contact{false, false};
  double base_distance = 1.0;  // target disc to base rectangle, m (<= 0 touching)
  Vec2 base_position = Vec2::Zero();
  Vec2 target_position = Vec2::Zero();
  std::array<double, 2> elbow_angle{1.0, 1.0};  // phi_2 of each arm, rad
};

struct OutcomeVerdict {
  Outcome outcome = Outcome::undecided;
  double time = 0.0;   // when it was decided
  std::string reason;  // in words, with the numbers that decided it
};

// Watches the signals step by step; the first rule that fires decides, and stays decided.
class OutcomeMonitor {
 public:
  explicit OutcomeMonitor(const OutcomeRules& rules);
  const OutcomeVerdict& update(const OutcomeSignals& s);
  // At the end of a run that was never decided: escape by time-out.
  const OutcomeVerdict& finish(double time);
  const OutcomeVerdict& verdict() const { return verdict_; }
  bool decided() const { return verdict_.outcome != Outcome::undecided; }

 private:
  void decide(Outcome outcome, double time, std::string reason);
  OutcomeRules rules_;
  OutcomeVerdict verdict_;
};

}  // namespace dualcap::scenario
