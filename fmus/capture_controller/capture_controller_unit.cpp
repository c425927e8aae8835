#include "capture_controller_unit.hpp"

#include <vector>

#include "dualcap/controller/parameter_fields.hpp"
#include "dualcap/plant/parameter_fields.hpp"
#include "dualcap/plant/state.hpp"

namespace dualcap::fmus {

using fmu::ValueReference;
using fmu::Variability;

namespace {

constexpr const char* kBodyAxes[] = {"x", "y", "theta", "vx", "vy", "omega"};
constexpr const char* kBodyUnits[] = {"m", "m", "rad", "m/s", "m/s", "rad/s"};
constexpr const char* kBodyWords[] = {"Position x", "Position y", "Angle", "Velocity x", "Velocity y",
                                      "Angular velocity"};

const char* phase_name(int phase) {
  static constexpr const char* kNames[] = {"approach", "contact", "tracking", "captured", "grasp"};
  return phase >= 0 && phase < 5 ? kNames[phase] : "?";
}

}  // namespace

CaptureControllerUnit::CaptureControllerUnit()
    : FieldUnit({.model_name = "CaptureController",
                 .model_identifier = "CaptureController",
                 .description = "Repeated-impact capture controller: capture sequence, target-path "
                                "tracking (Eqs. 10-22) and resolved motion rate control through the "
                                "generalized Jacobian; sampled at the start of each step, torques held",
                 .default_experiment = {.start_time = 0.0, .stop_time = 30.0, .tolerance = 1e-8,
                                        .step_size = 1e-3}}) {
  control_fields_ = declare(controller::controller_parameter_fields(), controller::ControllerParameters{});
  robot_fields_ = declare(plant::robot_parameter_fields(), plant::PlantParameters::paper());

  // Input start values: the Table 2 configuration at rest, the target between the hands.
  const plant::PlantState start = plant::paper_initial_state(plant::PlantParameters::paper(), 3.0, 0.0);
  std::vector<ValueReference> all_inputs, base_and_joint_angles, flags;
  for (int i = 0; i < 6; ++i) {
    const double s = i < 3 ? start.q[i] : start.qdot[i - 3];
    const auto vr = input(std::string("base.") + kBodyAxes[i], base_[i], s, kBodyUnits[i],
                          std::string(kBodyWords[i]) + " of the base centre of mass");
    all_inputs.push_back(vr);
    if (i < 3) base_and_joint_angles.push_back(vr);
  }
  for (int k = 0; k < plant::kArms; ++k) {
    const std::string arm = "arm" + std::to_string(k + 1);
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      const int at = plant::index::arm(k) + j;
      const auto vq = input(fmu::indexed(arm + ".q", j + 1), q_[k][j], start.q[at], "rad",
                            "Angle of joint " + std::to_string(j + 1) + " of arm " + std::to_string(k + 1));
      all_inputs.push_back(vq);
      base_and_joint_angles.push_back(vq);
    }
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      all_inputs.push_back(input(fmu::indexed(arm + ".qd", j + 1), qd_[k][j], start.qdot[plant::index::arm(k) + j], "rad/s",
                                 "Rate of joint " + std::to_string(j + 1) + " of arm " + std::to_string(k + 1)));
    }
  }
  for (int i = 0; i < 6; ++i) {
    const double s = i < 3 ? start.q[plant::index::target_x + i] : start.qdot[plant::index::target_x + i - 3];
    all_inputs.push_back(input(std::string("target.") + kBodyAxes[i], target_[i], s, kBodyUnits[i],
                               std::string(kBodyWords[i]) + " of the target centre of mass"));
  }
  for (int k = 0; k < 2; ++k) {
    const auto vr = input("contact" + std::to_string(k + 1), contact_[k], false,
                          "Hand tip " + std::to_string(k + 1) + " touches the target");
    all_inputs.push_back(vr);
    flags.push_back(vr);
  }

  auto discrete = [this](const std::string& name, double& v, const char* unit, const std::string& what) {
    return output(name, v, unit, what).variability(Variability::discrete);
  };
  for (int k = 0; k < plant::kArms; ++k) {
    const std::string arm = "arm" + std::to_string(k + 1);
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      discrete(fmu::indexed(arm + ".tau", j + 1), tau_[k][j], "N.m",
               "Torque command of joint " + std::to_string(j + 1) + " of arm " + std::to_string(k + 1))
          .depends_on(all_inputs);
    }
  }
  for (int k = 0; k < plant::kArms; ++k) {
    const std::string arm = "arm" + std::to_string(k + 1);
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      discrete(fmu::indexed(arm + ".qd_cmd", j + 1), qd_cmd_[k][j], "rad/s",
               "Joint-rate command of joint " + std::to_string(j + 1) + " of arm " + std::to_string(k + 1) +
                   " (resolved motion rate control)")
          .depends_on(all_inputs);
    }
  }
  output("phase", phase_, "Capture sequence: 0 approach, 1 contact, 2 tracking, 3 captured, 4 grasp").depends_on(flags);
  output("tracking_arm", tracking_arm_, "Arm tracking the target path: 0 none, 1, 2").depends_on(flags);
  output("impacts1", impacts_[0], "Number of impacts of hand 1 so far").depends_on(flags);
  output("impacts2", impacts_[1], "Number of impacts of hand 2 so far").depends_on(flags);
  output("captured", captured_, "The capture is confirmed (capture.rule; Sec. 4.2, steps 5-6)").depends_on(flags);
  output("failed_grasps", failed_grasps_, "Grasps that opened before they held").depends_on(flags);
  for (int k = 0; k < 2; ++k) {
    const std::string n = std::to_string(k + 1);
    discrete("manipulability" + n, manipulability_[k], "m2", "|det| of arm " + n + "'s block of J*")
        .depends_on(base_and_joint_angles);
  }
  for (int k = 0; k < 2; ++k) {
    const std::string n = std::to_string(k + 1);
    discrete("effective_manipulability" + n, effective_manipulability_[k], "m2",
             "Manipulability of arm " + n + " the singularity damping ramps on")
        .depends_on(base_and_joint_angles);
  }
  discrete("confluence.x", confluence_x_, "m", "Confluence point Q of the tracking hand, x (Eq. 17)")
      .depends_on(all_inputs);
  discrete("confluence.y", confluence_y_, "m", "Confluence point Q of the tracking hand, y (Eq. 17)")
      .depends_on(all_inputs);
  for (int k = 0; k < 2; ++k) {
    const std::string hand = "hand" + std::to_string(k + 1);
    discrete(hand + ".vx_cmd", hand_cmd_[k][0], "m/s", "Commanded velocity x of hand " + std::to_string(k + 1))
        .depends_on(all_inputs);
    discrete(hand + ".vy_cmd", hand_cmd_[k][1], "m/s", "Commanded velocity y of hand " + std::to_string(k + 1))
        .depends_on(all_inputs);
  }
  bind_internal_state(internal_);
}

void CaptureControllerUnit::read_parameters() {
  plant_ = plant::PlantParameters::paper();  // the target's mass properties: unused by the control law
  read(robot_fields_, plant_);
  control_ = {};
  read(control_fields_, control_);
  control_.tracking.target_radius = plant_.target.radius;
}

void CaptureControllerUnit::sample_inputs(double time) {
  in_.time = time;
  for (int i = 0; i < 3; ++i) {
    in_.q[i] = base_[i];
    in_.qdot[i] = base_[3 + i];
  }
  for (int k = 0; k < plant::kArms; ++k) {
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      in_.q[plant::index::arm(k) + j] = q_[k][j];
      in_.qdot[plant::index::arm(k) + j] = qd_[k][j];
    }
  }
  in_.target = {{target_[0], target_[1]}, target_[2], {target_[3], target_[4]}, target_[5]};
  in_.in_contact = contact_;
}

void CaptureControllerUnit::publish(const controller::ControllerOutputs& out) {
  for (int k = 0; k < plant::kArms; ++k) {
    for (int j = 0; j < plant::kLinksPerArm; ++j) {
      tau_[k][j] = out.joint_torque[3 * k + j];
      qd_cmd_[k][j] = out.joint_rate_command[3 * k + j];
    }
    hand_cmd_[k] = {out.hand_velocity_command[k].x(), out.hand_velocity_command[k].y()};
    manipulability_[k] = out.manipulability[k];
    effective_manipulability_[k] = out.effective_manipulability[k];
    impacts_[k] = out.sequence.impacts[k];
  }
  phase_ = static_cast<int>(out.sequence.phase);
  tracking_arm_ = out.sequence.tracking_arm + 1;  // -1, 0, 1 -> 0 none, 1, 2
  captured_ = out.sequence.phase == controller::Phase::captured;
  failed_grasps_ = out.sequence.failed_grasps;
  confluence_x_ = out.confluence_point.x();
  confluence_y_ = out.confluence_point.y();
}

void CaptureControllerUnit::build() {
  read_parameters();
  controller_.emplace(plant_, control_);
}

void CaptureControllerUnit::update_initial_outputs() {
  // A preview from the inputs as set: the sequence is only committed by fmi2DoStep.
  read_parameters();
  controller::CaptureController preview(plant_, control_);  // validates
  sample_inputs(experiment_start_);
  publish(preview.step(in_));
}

void CaptureControllerUnit::exit_initialization() {
  build();
  sample_inputs(experiment_start_);
  const controller::SequenceState before = controller_->sequence_state();
  const controller::HoldState hold_before = controller_->hold_state();
  publish(controller_->step(in_));
  controller_->set_sequence_state(before);
  controller_->set_hold_state(hold_before);
}

fmu::StepOutcome CaptureControllerUnit::do_step(double time, double step) {
  const int phase_before = phase_;
  sample_inputs(time);  // sample at the start of the step; torques held until the next one
  publish(controller_->step(in_));  // Sec. 4.2 sequence, Eqs. (10)-(22), rate control, servo
  if (phase_ != phase_before && logging(fmu::LogCategory::events)) {
    log(fmu::LogCategory::events, std::string("phase ") + phase_name(phase_before) + " -> " +
                                      phase_name(phase_) + " at t = " + std::to_string(time) +
                                      " (impacts " + std::to_string(impacts_[0]) + ", " +
                                      std::to_string(impacts_[1]) + ")");
  }
  return fmu::StepOutcome::complete(time + step);
}

void CaptureControllerUnit::reset() {
  controller_.reset();
  internal_ = {};
}

void CaptureControllerUnit::capture_internal_state() {
  internal_ = {};
  if (!controller_) return;
  const controller::SequenceState& s = controller_->sequence_state();
  internal_.built = 1;
  internal_.phase = static_cast<std::int64_t>(s.phase);
  internal_.tracking_arm = s.tracking_arm;
  internal_.last_contact_arm = s.last_contact_arm;
  for (int k = 0; k < 2; ++k) {
    internal_.impacts[k] = s.impacts[k];
  }
  internal_.grasp_holding = s.grasp.holding ? 1 : 0;
  internal_.grasp_confirmed = s.grasp.confirmed ? 1 : 0;
  internal_.grasp_since = s.grasp.since;
  internal_.failed_grasps = s.failed_grasps;
  for (std::size_t k = 0; k < 2; ++k) {
    internal_.touching[k] = s.touch[k].touching ? 1 : 0;
    internal_.impact_over[k] = s.touch[k].impact_over ? 1 : 0;
    internal_.touch_since[k] = s.touch[k].since;
    internal_.open_since[k] = s.touch[k].open_since;
  }
  const controller::HoldState& h = controller_->hold_state();
  for (std::size_t k = 0; k < 2; ++k) {
    internal_.held[k] = h.held[k] ? 1 : 0;
    internal_.engaged[k] = h.engaged[k] ? 1 : 0;
  }
  for (int i = 0; i < 6; ++i) {
    internal_.hold_reference[static_cast<std::size_t>(i)] = h.reference[i];
    internal_.hold_rate_command[static_cast<std::size_t>(i)] = h.rate_command[i];
  }
  internal_.hold_time = h.time;
}

void CaptureControllerUnit::restore_internal_state() {
  if (internal_.built == 0) {
    controller_.reset();
    return;
  }
  build();  // from the restored parameters; cheap, and no solver history to keep
  controller::SequenceState s;
  s.phase = static_cast<controller::Phase>(internal_.phase);
  s.tracking_arm = static_cast<int>(internal_.tracking_arm);
  s.last_contact_arm = static_cast<int>(internal_.last_contact_arm);
  for (int k = 0; k < 2; ++k) {
    s.impacts[k] = static_cast<int>(internal_.impacts[k]);
  }
  s.grasp = {internal_.grasp_holding != 0, internal_.grasp_since, internal_.grasp_confirmed != 0};
  s.failed_grasps = static_cast<int>(internal_.failed_grasps);
  for (std::size_t k = 0; k < 2; ++k) {
    s.touch[k] = {internal_.touching[k] != 0, internal_.impact_over[k] != 0, internal_.touch_since[k],
                  internal_.open_since[k]};
  }
  controller_->set_sequence_state(s);
  controller::HoldState h;
  for (std::size_t k = 0; k < 2; ++k) {
    h.held[k] = internal_.held[k] != 0;
    h.engaged[k] = internal_.engaged[k] != 0;
  }
  for (int i = 0; i < 6; ++i) {
    h.reference[i] = internal_.hold_reference[static_cast<std::size_t>(i)];
    h.rate_command[i] = internal_.hold_rate_command[static_cast<std::size_t>(i)];
  }
  h.time = internal_.hold_time;
  controller_->set_hold_state(h);
}

}  // namespace dualcap::fmus
