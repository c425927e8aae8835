// Capture as a held grasp (Sec. 4.2 step 5, "final capture state"; Sec. 6.1.3: base and target
// then rotate together; docs/MODEL.md §5.4). One definition, used by the controller's capture
// sequence and by the outcome rules alike: both feed confirm_grasp() the same signals at the
// same communication points, so they decide the same capture at the same instant.
#pragma once

#include "dualcap/planar.hpp"

namespace dualcap::controller {

enum class CaptureRule : int {
  simultaneous_touch = 0,  // the earlier reading: both hands in contact in one communication step
  held_grasp = 1,          // both contacts held for hold_time and the target at rest on the robot
};

// The frame in which the hands close in once both touch (docs/MODEL.md §5.4).
enum class GraspFrame : int {
  target = 0,  // each hand at the target's velocity plus the squeeze (the earlier reading)
  robot = 1,   // each hand at the velocity the base carries at its tip plus the squeeze
};

struct GraspParameters {
  CaptureRule rule = CaptureRule::held_grasp;
  // robot: the hands hold the target still on the robot, so the contacts' damping and friction
  // brake its motion relative to the base; moving with the target instead leaves that motion
  // undamped, and the grasp escorts the target away.
  GraspFrame frame = GraspFrame::robot;
  // s. Longer than any single impact: a touch against an effective mass m <= m_t lasts at most
  // pi sqrt(m_t / k) = 0.197 s (3.55 kg, k = 900 N/m; the damper only shortens it), so two
  // contacts that both outlast it are not a simultaneous bounce. 0.25 s keeps a 25 % margin for
  // the damping's phase lag and the sampling (docs/MODEL.md §5.4).
  double hold_time = 0.25;
  // m/s: while both hands touch, each closes in towards the target's centre at this speed
  // (relative to the frame above). A blocked velocity servo turns it into a steady squeeze force
  // F ~ G v / |J|^2 (sub-newton here: sub-millimetre penetration, far from the joint torque
  // limit), and that force's Coulomb friction brakes the spin. 20 mm/s is 40 % of the slowest
  // approach speed of the paper's grid (0.05 m/s): a squeeze, not a new impact.
  double squeeze_speed = 0.02;
  // Held = the target moves with the robot's base: the velocity of the target's centre relative
  // to the base-frame point at the same place, and the spin relative to the base's, below these.
  // 10 mm/s is a fifth of the slowest V_h (a bouncing target leaves faster, with e ~ 0.7-0.85);
  // 0.1 rad/s is 1/30 of the initial spin, and turns the target surface by 3 mm over hold_time.
  double max_relative_speed = 0.01;
  double max_relative_spin = 0.1;
  void validate() const;  // throws dualcap::FieldError naming the field
};

// The target's motion relative to the robot's base (rigid-body velocity of the base frame at
// the target's centre).
struct RelativeMotion {
  double speed = 0.0;  // |v_t - (v_b + omega_b x (p_t - p_b))|, m/s
  double spin = 0.0;   // omega_t - omega_b, rad/s
};
RelativeMotion relative_motion(const BodyState2& base, const BodyState2& target);

struct GraspState {
  bool holding = false;     // both hands in contact since `since`, without a break
  double since = 0.0;       // s
  bool confirmed = false;   // terminal
  bool operator==(const GraspState&) const = default;
};

// Advances `state` on one communication point; true once the capture is confirmed. Under
// simultaneous_touch any point with both contacts confirms. A contact that opens ends the
// holding (the caller returns to repeated impacts).
bool confirm_grasp(const GraspParameters& params, GraspState& state, double time,
                   bool both_in_contact, const RelativeMotion& relative);

}  // namespace dualcap::controller
