// The robot's controller: capture sequence + path tracking -> desired hand twists ->
// resolved motion rate control through the generalized Jacobian -> joint torques.
#pragma once

#include <array>

#include "dualcap/controller/capture_sequence.hpp"
#include "dualcap/controller/path_tracking.hpp"
#include "dualcap/plant/robot_model.hpp"

namespace dualcap::controller {

struct ControllerParameters {
  PathTrackingParameters tracking;
  double approach_speed = 0.25;     // V_h, m/s (Table 2: hand 1 at +V_h x, hand 2 at -V_h x)
  double joint_rate_gain = 2.0;     // N m s/rad: tau = gain * (phidot_d - phidot)
  double max_joint_torque = 50.0;   // N m, per joint saturation
  double singularity_damping = 1e-3;      // damped least squares lambda (at manipulability 0)
  double manipulability_threshold = 1e-4; // |det J*_kk| below which damping ramps in
  void validate() const;  // throws std::invalid_argument naming the field
};

struct ControllerInputs {
  plant::RobotVector q = plant::RobotVector::Zero();
  plant::RobotVector qdot = plant::RobotVector::Zero();
  BodyState2 target;
  std::array<bool, 2> in_contact{false, false};
};

struct ControllerOutputs {
  plant::JointVector joint_torque = plant::JointVector::Zero();
  plant::JointVector joint_rate_command = plant::JointVector::Zero();
  std::array<Vec2, 2> hand_velocity_command{Vec2::Zero(), Vec2::Zero()};  // v_h^{k,d}
  std::array<double, 2> manipulability{0.0, 0.0};  // |det| of each arm's block of J*
  Vec2 confluence_point = Vec2::Zero();            // Q of the tracking arm (zero otherwise)
  SequenceState sequence;
};

class CaptureController {
 public:
  CaptureController(const plant::PlantParameters& plant, const ControllerParameters& params);

  // One discrete control step: samples the inputs, updates the sequence, returns torques.
  const ControllerOutputs& step(const ControllerInputs& in);

  const SequenceState& sequence_state() const { return sequence_.state(); }
  void set_sequence_state(const SequenceState& s) { sequence_.set_state(s); }
  const ControllerOutputs& outputs() const { return out_; }
  const ControllerParameters& parameters() const { return params_; }

 private:
  plant::RobotModel model_;
  ControllerParameters params_;
  CaptureSequence sequence_;
  plant::RobotKinematics kin_;
  ControllerOutputs out_;
};

}  // namespace dualcap::controller
