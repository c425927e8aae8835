// The outcome rules of the parametric analysis (Sec. 6.2, docs/MODEL.md §5), implemented once and
// applied identically to single cases and to sweeps, whatever path produced the signals.
#pragma once

#include <array>

#include "dualcap/controller/grasp.hpp"
#include "dualcap/planar.hpp"
#include "dualcap/plant/parameters.hpp"
#include "dualcap/scenario/outcome.hpp"

namespace dualcap::scenario {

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
