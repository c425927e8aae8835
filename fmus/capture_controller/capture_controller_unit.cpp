#include "capture_controller_unit.hpp"

#include <numbers>
#include <vector>

#include "dualcap/plant/state.hpp"

namespace dualcap::fmus {

using fmu::Check;
using fmu::ValueReference;
using fmu::Variability;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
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
    : RobotUnit({.model_name = "CaptureController",
                 .model_identifier = "CaptureController",
                 .description = "Repeated-impact capture controller: capture sequence, target-path "
                                "tracking (Eqs. 10-22) and resolved motion rate control through the "
                                "generalized Jacobian; sampled at the start of each step, torques held",
                 .default_experiment = {.start_time = 0.0, .stop_time = 30.0, .tolerance = 1e-8,
                                        .step_size = 1e-3}}) {
  const controller::ControllerParameters d;
  parameter("control.tracking_angle", tracking_angle_deg_, d.tracking.tracking_angle / kDegree, "deg",
            "theta_h: direction of the tracking hand's path (Sec. 4.1, Sec. 6: 65 deg)")
      .min(0).max(180).library_field("tracking.tracking_angle");
  parameter("control.speed_ratio", speed_ratio_, d.tracking.speed_ratio, "",
            "K_h: hand speed over target speed (Eq. 19)")
      .check(Check::positive).library_field("tracking.speed_ratio");
  parameter("control.contact_angle", contact_angle_deg_, d.tracking.contact_angle / kDegree, "deg",
            "theta_p: contact point on the target surface (Eq. 11, Sec. 6: 0 deg)")
      .library_field("tracking.contact_angle");
  parameter("control.approach_speed", approach_speed_, d.approach_speed, "m/s",
            "V_h: approach speed of both hands (Table 2); match the plant's init.approach_speed")
      .check(Check::non_negative).library_field("approach_speed");
  parameter("control.confluence_offset", confluence_offset_, d.tracking.confluence_offset, "m",
            "Moves the aim point outward from x_p; r_s makes the hand arrive touching (docs/MODEL.md §4)")
      .check(Check::non_negative).library_field("tracking.confluence_offset");
  parameter("control.joint_rate_gain", joint_rate_gain_, d.joint_rate_gain, "N.m.s/rad",
            "Joint-rate servo gain: tau = gain (phidot_d - phidot)")
      .check(Check::positive).library_field("joint_rate_gain");
  parameter("control.hold_stiffness", hold_stiffness_, d.hold_stiffness, "N.m/rad",
            "Joint stiffness of a held arm about its reference, which keeps the hand still in the "
            "inertial frame (0: the rate servo alone; stable for hold_stiffness * step / 2 < joint_rate_gain)")
      .check(Check::non_negative).library_field("hold_stiffness");
  parameter("control.hold_engage_speed", hold_engage_speed_, d.hold_engage_speed, "m/s",
            "A held arm's stiffness engages once its hand is slower than this; until then the rate "
            "servo stops it (0: at once)")
      .check(Check::non_negative).library_field("hold_engage_speed");
  parameter("control.max_joint_torque", max_joint_torque_, d.max_joint_torque, "N.m",
            "Joint torque saturation")
      .check(Check::positive).library_field("max_joint_torque");
  parameter("control.singularity_damping", singularity_damping_, d.singularity_damping, "m",
            "Damped least-squares lambda at manipulability 0")
      .check(Check::non_negative).library_field("singularity_damping");
  parameter("control.manipulability_threshold", manipulability_threshold_, d.manipulability_threshold,
            "m2", "Effective manipulability below which the damping ramps in")
      .check(Check::non_negative).library_field("manipulability_threshold");
  parameter("control.rest_speed", rest_speed_, d.tracking.rest_speed, "m/s",
            "Hand speed towards x_p when the target is at rest")
      .check(Check::non_negative).library_field("tracking.rest_speed");
  parameter("control.rest_at_approach_speed", rest_at_approach_speed_, d.rest_at_approach_speed,
            "A target at rest is approached at V_h (control.approach_speed) instead of control.rest_speed")
      .library_field("rest_at_approach_speed");
  parameter("control.tracking_sense", tracking_sense_, static_cast<int>(d.tracking.sense),
            "0: theta_h turns the target's direction the same way for both arms (the earlier reading); "
            "1: of the two paths at theta_h, the one whose confluence point the target reaches first")
      .min(0).max(1).library_field("tracking.sense");
  parameter("control.rest_velocity", rest_velocity_, d.tracking.rest_velocity, "m/s",
            "Target speed below which the target counts as at rest")
      .check(Check::positive).library_field("tracking.rest_velocity");
  parameter("control.max_hand_speed", max_hand_speed_, d.tracking.max_hand_speed, "m/s",
            "Cap on the tracking hand speed of Eq. (19)")
      .check(Check::positive).library_field("tracking.max_hand_speed");
  // The capture (docs/MODEL.md §5.4): one definition, shared with the outcome rules.
  parameter("capture.rule", capture_rule_, static_cast<int>(d.grasp.rule),
            "0: both hands in contact in one step (the earlier reading); 1: a held grasp")
      .min(0).max(1).library_field("grasp.rule");
  parameter("capture.grasp_frame", grasp_frame_, static_cast<int>(d.grasp.frame),
            "Both hands touching: they close in relative to 0 the target (the earlier reading), 1 the robot")
      .min(0).max(1).library_field("grasp.frame");
  parameter("capture.longest_impact", longest_impact_, d.impact.longest_impact, "s",
            "An impact lasting this long is over even if the overlap remains (0: while the overlap lasts)")
      .check(Check::non_negative).library_field("impact.longest_impact");
  parameter("capture.release_time", release_time_, d.impact.release_time, "s",
            "A contact that reopens within this time of its end is the same impact (0: every rising edge)")
      .check(Check::non_negative).library_field("impact.release_time");
  parameter("capture.hold_time", hold_time_, d.grasp.hold_time, "s",
            "Both contacts held without a break at least this long (longer than one impact)")
      .check(Check::non_negative).library_field("grasp.hold_time");
  parameter("capture.squeeze_speed", squeeze_speed_, d.grasp.squeeze_speed, "m/s",
            "While both hands touch: each closes in towards the target centre at this speed")
      .check(Check::non_negative).library_field("grasp.squeeze_speed");
  parameter("capture.max_relative_speed", max_relative_speed_, d.grasp.max_relative_speed, "m/s",
            "Held: target centre velocity relative to the base frame below this")
      .check(Check::positive).library_field("grasp.max_relative_speed");
  parameter("capture.max_relative_spin", max_relative_spin_, d.grasp.max_relative_spin, "rad/s",
            "Held: target spin relative to the base below this")
      .check(Check::positive).library_field("grasp.max_relative_spin");
  declare_plant_parameters(plant_, false);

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

controller::ControllerParameters CaptureControllerUnit::controller_parameters() const {
  controller::ControllerParameters p;
  p.tracking.tracking_angle = tracking_angle_deg_ * kDegree;
  p.tracking.speed_ratio = speed_ratio_;
  p.tracking.contact_angle = contact_angle_deg_ * kDegree;
  p.tracking.target_radius = plant_.target.radius;
  p.tracking.confluence_offset = confluence_offset_;
  p.tracking.rest_speed = rest_speed_;
  p.tracking.rest_velocity = rest_velocity_;
  p.tracking.max_hand_speed = max_hand_speed_;
  p.tracking.sense = static_cast<controller::TrackingSense>(tracking_sense_);
  p.rest_at_approach_speed = rest_at_approach_speed_;
  p.hold_stiffness = hold_stiffness_;
  p.hold_engage_speed = hold_engage_speed_;
  p.grasp.frame = static_cast<controller::GraspFrame>(grasp_frame_);
  p.impact.longest_impact = longest_impact_;
  p.impact.release_time = release_time_;
  p.approach_speed = approach_speed_;
  p.joint_rate_gain = joint_rate_gain_;
  p.max_joint_torque = max_joint_torque_;
  p.singularity_damping = singularity_damping_;
  p.manipulability_threshold = manipulability_threshold_;
  p.grasp.rule = static_cast<controller::CaptureRule>(capture_rule_);
  p.grasp.hold_time = hold_time_;
  p.grasp.squeeze_speed = squeeze_speed_;
  p.grasp.max_relative_speed = max_relative_speed_;
  p.grasp.max_relative_spin = max_relative_spin_;
  return p;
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

void CaptureControllerUnit::build() { controller_.emplace(plant_, controller_parameters()); }

void CaptureControllerUnit::update_initial_outputs() {
  // A preview from the inputs as set: the sequence is only committed by fmi2DoStep.
  controller::CaptureController preview(plant_, controller_parameters());  // validates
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
