#include "dualcap/scenario/outcome_monitor.hpp"

#include <cmath>
#include <cstdio>
#include "dualcap/field_error.hpp"

namespace dualcap::scenario {

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::undecided: return "undecided";
    case Outcome::capture: return "capture";
    case Outcome::base_collision: return "base_collision";
    case Outcome::escape: return "escape";
  }
  return "unknown";
}

namespace {
constexpr Reason kReasons[] = {Reason::none,         Reason::grasp_held,          Reason::simultaneous_touch,
                               Reason::base_touched, Reason::arm_cannot_reach,    Reason::arm_singular,
                               Reason::target_out_of_reach, Reason::end_time};
}  // namespace

const char* to_string(Reason reason) {
  switch (reason) {
    case Reason::none: return "none";
    case Reason::grasp_held: return "grasp_held";
    case Reason::simultaneous_touch: return "simultaneous_touch";
    case Reason::base_touched: return "base_touched";
    case Reason::arm_cannot_reach: return "arm_cannot_reach";
    case Reason::arm_singular: return "arm_singular";
    case Reason::target_out_of_reach: return "target_out_of_reach";
    case Reason::end_time: return "end_time";
  }
  return "unknown";
}

Reason parse_reason(std::string_view text) {
  for (const Reason r : kReasons) {
    if (text == to_string(r)) return r;
  }
  return Reason::none;
}

void OutcomeRules::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0)) throw FieldError(name, "finite and > 0", v);
  };
  positive(end_time, "end_time");
  positive(reach_limit, "reach_limit");
  positive(singular_elbow_sine, "singular_elbow_sine");
  if (singular_elbow_sine >= 1.0) throw FieldError("singular_elbow_sine", "< 1", singular_elbow_sine);
}

OutcomeModel OutcomeModel::of(const plant::PlantParameters& plant, const controller::GraspParameters& grasp) {
  OutcomeModel m;
  m.grasp = grasp;
  for (int k = 0; k < plant::kArms; ++k) {
    m.shoulder[k] = plant.arms[k].shoulder;
    for (const plant::LinkParameters& link : plant.arms[k].links) m.reach[k] += link.length;
  }
  return m;
}

OutcomeMonitor::OutcomeMonitor(const OutcomeRules& rules, const OutcomeModel& model)
    : rules_(rules), model_(model) {
  rules_.validate();
  model_.grasp.validate();
}

namespace {
// The verdict's words, formatted once per run, never per step.
std::string words(const OutcomeVerdict& v) {
  char buf[256];
  switch (v.reason_kind) {
    case Reason::grasp_held:
      std::snprintf(buf, sizeof buf, "the grasp holds at t = %.3f s (both hands in contact for %.3f s, the target "
                    "at rest on the robot)", v.time, v.value);
      break;
    case Reason::simultaneous_touch:
      std::snprintf(buf, sizeof buf, "both hands in contact at t = %.3f s", v.time);
      break;
    case Reason::base_touched:
      std::snprintf(buf, sizeof buf, "target touches the base at t = %.3f s (distance %.4f m)", v.time, v.value);
      break;
    case Reason::arm_cannot_reach:
      std::snprintf(buf, sizeof buf, "arm %d cannot reach its confluence point at t = %.3f s (%.3f m from its shoulder "
                    "> its reach)", v.arm, v.time, v.value);
      break;
    case Reason::arm_singular:
      std::snprintf(buf, sizeof buf, "arm %d singular at t = %.3f s (|sin phi_2| = %.4f)", v.arm, v.time, v.value);
      break;
    case Reason::target_out_of_reach:
      std::snprintf(buf, sizeof buf, "target out of reach at t = %.3f s (%.3f m from the base)", v.time, v.value);
      break;
    case Reason::end_time:
      std::snprintf(buf, sizeof buf, "no capture by the end time t = %.3f s", v.time);
      break;
    case Reason::none: buf[0] = '\0'; break;
  }
  return buf;
}
}  // namespace

void OutcomeMonitor::decide(Outcome outcome, Reason reason, int arm, double time, double value) {
  verdict_ = {outcome, reason, arm, time, value, {}};
  verdict_.reason = words(verdict_);
}

const OutcomeVerdict& OutcomeMonitor::update(const OutcomeSignals& s) {
  if (decided()) return verdict_;
  const bool both = s.in_contact[0] && s.in_contact[1];
  const controller::RelativeMotion relative = controller::relative_motion(s.base, s.target);
  if (controller::confirm_grasp(model_.grasp, grasp_, s.time, both, relative)) {
    const bool held = model_.grasp.rule == controller::CaptureRule::held_grasp;
    decide(Outcome::capture, held ? Reason::grasp_held : Reason::simultaneous_touch, 0, s.time,
           s.time - grasp_.since);
    return verdict_;
  }
  if (s.base_distance <= 0.0) {
    decide(Outcome::base_collision, Reason::base_touched, 0, s.time, s.base_distance);
    return verdict_;
  }
  if (const double d = (s.target.position - s.base.position).norm(); d > rules_.reach_limit) {
    decide(Outcome::escape, Reason::target_out_of_reach, 0, s.time, d);
    return verdict_;
  }
  for (int k = 0; k < 2; ++k) {
    const double sine = std::abs(std::sin(s.elbow_angle[k]));
    if (sine < rules_.singular_elbow_sine) {
      decide(Outcome::escape, Reason::arm_singular, k + 1, s.time, sine);
      return verdict_;
    }
  }
  if (s.tracking_arm == 0 || s.tracking_arm == 1) {
    // Sec. 6.2: "one arm does not reach the contact point". The confluence point the law sends
    // the tracking hand to lies beyond the arm's reach: the hand cannot get there.
    const auto k = static_cast<std::size_t>(s.tracking_arm);
    const double c = std::cos(s.base.angle), sn = std::sin(s.base.angle);
    const Vec2& local = model_.shoulder[k];
    const Vec2 shoulder = s.base.position + Vec2(c * local.x() - sn * local.y(), sn * local.x() + c * local.y());
    if (const double d = (s.confluence_point - shoulder).norm(); d > model_.reach[k]) {
      decide(Outcome::escape, Reason::arm_cannot_reach, s.tracking_arm + 1, s.time, d);
      return verdict_;
    }
  }
  if (s.time >= rules_.end_time) finish(s.time);
  return verdict_;
}

const OutcomeVerdict& OutcomeMonitor::finish(double time) {
  if (!decided()) decide(Outcome::escape, Reason::end_time, 0, time, time);
  return verdict_;
}

}  // namespace dualcap::scenario
