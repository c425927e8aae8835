// The robot's controller: capture sequence + path tracking -> desired hand twists ->
// resolved motion rate control through the generalized Jacobian -> joint torques.
#pragma once

#include <array>

#include "dualcap/controller/capture_sequence.hpp"
#include "dualcap/controller/grasp.hpp"
#include "dualcap/controller/path_tracking.hpp"
#include "dualcap/plant/robot_model.hpp"

namespace dualcap::controller {

// The smallest eigenvalue of the joint inertia H* (base floating) of the paper's robot over its
// elbow angles, kg m^2 (a stretched elbow; tests/controller/test_servo.cpp measures it). The
// sampled rate servo is stable for h G / lambda < 2 (capture_controller.cpp): for the paper's
// robot up to the step servo_step_limit(G).
inline constexpr double kPaperRobotSmallestJointInertia = 0.0014;
[[nodiscard]] constexpr double servo_step_limit(double joint_rate_gain) {
  return 2.0 * kPaperRobotSmallestJointInertia / joint_rate_gain;
}

struct ControllerParameters {
  PathTrackingParameters tracking;
  GraspParameters grasp;  // when both hands touch, and when that is a capture (docs/MODEL.md §5.4)
  ImpactParameters impact;  // when a touch is an impact, and when it is over (docs/MODEL.md §4)
  double approach_speed = 0.25;     // V_h, m/s (Table 2: hand 1 at +V_h x, hand 2 at -V_h x)
  // A target at rest (|v_t| < tracking.rest_velocity) is approached at V_h, the speed of step (1)
  // of Sec. 4.2, instead of tracking.rest_speed: Eq. (19) gives zero there.
  bool rest_at_approach_speed = true;
  // N m s/rad: tau = gain * (phidot_d - phidot). Stable at a 1 ms step for every pose and free
  // of overshoot near the working pose; design and measurements in capture_controller.cpp.
  double joint_rate_gain = 2.0;
  // N m/rad: a held arm (Sec. 4.2 (3): both arms while an impact is under way, the other arm
  // while one tracks) adds tau += stiffness (phi_ref - phi), phi_ref latched when the hold begins
  // and advanced by the joint rates that keep the hand still in the inertial frame. The rate
  // servo alone yields to the impact and absorbs the target; this makes the wrist compliance
  // (900 N/m), not the servo, set the rebound. Stability and scale in capture_controller.cpp.
  // 0: the rate servo alone (the earlier reading).
  double hold_stiffness = 800.0;
  // m/s: the stiffness engages once the held hand is slower than this in the inertial frame;
  // until then the rate servo stops the arm at its own bandwidth (time constant about 46 ms), as
  // an arm that was moving when the hold began is stopped. 10 mm/s: the grasp's "at rest" speed,
  // a fifth of the slowest V_h. A hand at rest when the hold begins is held at once. 0: the
  // stiffness engages at once, and a moving arm is stopped within about 20 ms.
  double hold_engage_speed = 0.01;
  double max_joint_torque = 50.0;   // N m, per joint saturation
  // Damped least squares lambda at manipulability 0, m: a singular direction then gets at most
  // 1 / (2 lambda) = 25 rad/s of joint rate per m/s of commanded hand rate.
  double singularity_damping = 0.02;
  // m^2: effective manipulability (ControllerOutputs) below which the damping ramps in. The
  // Table 2 pose has 1.1e-2 (arm block 1.8e-2) and ||J*^-1|| = 22 rad/s per m/s; along an elbow
  // sweep 2e-3 is reached at ||J*^-1|| ~ 80 rad/s per m/s.
  double manipulability_threshold = 2e-3;
  void validate() const;  // throws std::invalid_argument naming the field
};

struct ControllerInputs {
  double time = 0.0;  // s, of the communication point (the grasp's hold time)
  plant::RobotVector q = plant::RobotVector::Zero();
  plant::RobotVector qdot = plant::RobotVector::Zero();
  BodyState2 target;
  std::array<bool, 2> in_contact{false, false};
};

// The held arms' joint references: part of the controller's state (FMU state included).
struct HoldState {
  std::array<bool, 2> held{false, false};     // the arm held at the previous control point
  std::array<bool, 2> engaged{false, false};  // its stiffness engaged (the arm has stopped)
  plant::JointVector reference = plant::JointVector::Zero();      // phi_ref of the held arms
  plant::JointVector rate_command = plant::JointVector::Zero();   // phidot_d of that point
  double time = 0.0;                                              // s, of that point
  bool operator==(const HoldState&) const = default;
};

struct ControllerOutputs {
  plant::JointVector joint_torque = plant::JointVector::Zero();
  plant::JointVector joint_rate_command = plant::JointVector::Zero();
  std::array<Vec2, 2> hand_velocity_command{Vec2::Zero(), Vec2::Zero()};  // v_h^{k,d}
  std::array<double, 2> manipulability{0.0, 0.0};  // |det| of each arm's block of J*
  // What the damping ramps on: min(|det J*_kk|, |det J*| / |det J*_jj|). The second term is arm
  // k's manipulability with the other arm j meeting its own command; it catches singularities
  // of the full J* that the base coupling creates while both blocks are regular.
  std::array<double, 2> effective_manipulability{0.0, 0.0};
  Vec2 confluence_point = Vec2::Zero();            // Q of the tracking arm (zero otherwise)
  RelativeMotion relative;                         // the target on the base (grasp confirmation)
  SequenceState sequence;
};

class CaptureController {
 public:
  CaptureController(const plant::PlantParameters& plant, const ControllerParameters& params);

  // One discrete control step: samples the inputs, updates the sequence, returns torques.
  const ControllerOutputs& step(const ControllerInputs& in);
  // The same step on the robot model already evaluated at (in.q, in.qdot) with the same plant
  // parameters (RobotModel::evaluate or evaluate_control): the in-process engine passes the
  // plant's own evaluation instead of a second one. The entries read are the same bits either
  // way (tests/plant Kinematics.ControlEvaluationMatchesTheFullOneBitForBit).
  const ControllerOutputs& step(const ControllerInputs& in, const plant::RobotKinematics& kin);

  const SequenceState& sequence_state() const { return sequence_.state(); }
  void set_sequence_state(const SequenceState& s) { sequence_.set_state(s); }
  const HoldState& hold_state() const { return hold_; }
  void set_hold_state(const HoldState& h) { hold_ = h; }
  const ControllerOutputs& outputs() const { return out_; }
  const ControllerParameters& parameters() const { return params_; }

 private:
  // The arms whose hand command is "hold still" in this phase.
  std::array<bool, 2> held_arms(const SequenceState& seq) const;

  plant::RobotModel model_;
  ControllerParameters params_;
  PathTrackingParameters tracking_;  // params_.tracking with the rest speed resolved
  CaptureSequence sequence_;
  HoldState hold_;
  plant::RobotKinematics kin_;
  ControllerOutputs out_;
};

}  // namespace dualcap::controller
