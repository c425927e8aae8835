// The outcome rules of the parametric analysis (Sec. 6.2, docs/MODEL.md §5), implemented once and
// applied identically to single cases and to sweeps, whatever path produced the signals.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "dualcap/controller/grasp.hpp"
#include "dualcap/planar.hpp"
#include "dualcap/plant/parameters.hpp"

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

// What the rules need of the robot and the controller of the run: the capture rule (the very
// parameters the controller confirms its grasp with) and each arm's reach (its shoulder in the
// base frame; the tip-sphere centre can be at most L1 + L2 + L3 from it).
struct OutcomeModel {
  controller::GraspParameters grasp;
  std::array<Vec2, 2> shoulder{Vec2::Zero(), Vec2::Zero()};
  std::array<double, 2> reach{0.0, 0.0};
  static OutcomeModel of(const plant::PlantParameters& plant, const controller::GraspParameters& grasp);
};

// The signals the rules read at one communication point.
struct OutcomeSignals {
  double time = 0.0;
  std::array<bool, 2> in_contact{false, false};
  double base_distance = 1.0;  // target disc to base rectangle, m (<= 0 touching)
  BodyState2 base;             // the base's centre of mass: pose and twist
  BodyState2 target;           // the target's centre of mass
  std::array<double, 2> elbow_angle{1.0, 1.0};  // phi_2 of each arm, rad
  int tracking_arm = -1;                        // 0 or 1 while an arm tracks (controller), else -1
  Vec2 confluence_point = Vec2::Zero();         // its confluence point Q (controller)
};

struct OutcomeVerdict {
  Outcome outcome = Outcome::undecided;
  Reason reason_kind = Reason::none;
  int arm = 0;          // 1 or 2 for arm_cannot_reach / arm_singular, else 0
  double time = 0.0;    // when it was decided
  double value = 0.0;   // the number that decided it (distance, |sin phi_2|, hold time, ...)
  std::string reason;   // for people: the fields above in words (formatted once, when decided)
};

// Watches the signals step by step; the first rule that fires decides, and stays decided.
class OutcomeMonitor {
 public:
  OutcomeMonitor(const OutcomeRules& rules, const OutcomeModel& model);
  const OutcomeVerdict& update(const OutcomeSignals& s);
  // At the end of a run that was never decided: escape by time-out.
  const OutcomeVerdict& finish(double time);
  const OutcomeVerdict& verdict() const { return verdict_; }
  bool decided() const { return verdict_.outcome != Outcome::undecided; }

 private:
  void decide(Outcome outcome, Reason reason, int arm, double time, double value);
  OutcomeRules rules_;
  OutcomeModel model_;
  controller::GraspState grasp_;
  OutcomeVerdict verdict_;
};

}  // namespace dualcap::scenario
