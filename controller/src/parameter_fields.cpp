#include "dualcap/controller/parameter_fields.hpp"

namespace dualcap::controller {
namespace {

ParameterFields<ControllerParameters> make_fields() {
  FieldTableBuilder<ControllerParameters> b;
  using R = FieldRule;
  auto& theta_h = b.degrees("control.tracking_angle", "tracking.tracking_angle",
                            "theta_h: direction of the tracking hand's path (Sec. 4.1, Sec. 6: 65 deg)",
                            [](auto& p) -> auto& { return p.tracking.tracking_angle; });
  theta_h.min = 0.0;
  theta_h.max = 180.0;
  b.real("control.speed_ratio", "", R::positive, "tracking.speed_ratio", "K_h: hand speed over target speed (Eq. 19)",
         [](auto& p) -> auto& { return p.tracking.speed_ratio; });
  b.degrees("control.contact_angle", "tracking.contact_angle",
            "theta_p: contact point on the target surface (Eq. 11, Sec. 6: 0 deg)",
            [](auto& p) -> auto& { return p.tracking.contact_angle; });
  b.real("control.approach_speed", "m/s", R::non_negative, "approach_speed",
         "V_h: approach speed of both hands (Table 2); match the plant's init.approach_speed",
         [](auto& p) -> auto& { return p.approach_speed; });
  b.real("control.confluence_offset", "m", R::non_negative, "tracking.confluence_offset",
         "Moves the aim point outward from x_p; r_s makes the hand arrive touching (docs/MODEL.md §4)",
         [](auto& p) -> auto& { return p.tracking.confluence_offset; });
  b.real("control.joint_rate_gain", "N.m.s/rad", R::positive, "joint_rate_gain",
         "Joint-rate servo gain: tau = gain (phidot_d - phidot)", [](auto& p) -> auto& { return p.joint_rate_gain; });
  b.real("control.hold_stiffness", "N.m/rad", R::non_negative, "hold_stiffness",
         "Joint stiffness of a held arm about its reference, which keeps the hand still in the "
         "inertial frame (0: the rate servo alone; stable for hold_stiffness * step / 2 < joint_rate_gain)",
         [](auto& p) -> auto& { return p.hold_stiffness; });
  b.real("control.hold_engage_speed", "m/s", R::non_negative, "hold_engage_speed",
         "A held arm's stiffness engages once its hand is slower than this; until then the rate "
         "servo stops it (0: at once)",
         [](auto& p) -> auto& { return p.hold_engage_speed; });
  b.real("control.max_joint_torque", "N.m", R::positive, "max_joint_torque", "Joint torque saturation",
         [](auto& p) -> auto& { return p.max_joint_torque; });
  b.real("control.singularity_damping", "m", R::non_negative, "singularity_damping",
         "Damped least-squares lambda at manipulability 0", [](auto& p) -> auto& { return p.singularity_damping; });
  b.real("control.manipulability_threshold", "m2", R::non_negative, "manipulability_threshold",
         "Effective manipulability below which the damping ramps in",
         [](auto& p) -> auto& { return p.manipulability_threshold; });
  b.real("control.rest_speed", "m/s", R::non_negative, "tracking.rest_speed",
         "Hand speed towards x_p when the target is at rest", [](auto& p) -> auto& { return p.tracking.rest_speed; });
  b.boolean("control.rest_at_approach_speed", "rest_at_approach_speed",
            "A target at rest is approached at V_h (control.approach_speed) instead of control.rest_speed",
            [](auto& p) -> auto& { return p.rest_at_approach_speed; });
  b.integer("control.tracking_sense", "tracking.sense",
            "0: theta_h turns the target's direction the same way for both arms (the earlier reading); "
            "1: of the two paths at theta_h, the one whose confluence point the target reaches first",
            [](auto& p) -> auto& { return p.tracking.sense; }, 0, 1);
  b.real("control.rest_velocity", "m/s", R::positive, "tracking.rest_velocity",
         "Target speed below which the target counts as at rest", [](auto& p) -> auto& { return p.tracking.rest_velocity; });
  b.real("control.max_hand_speed", "m/s", R::positive, "tracking.max_hand_speed",
         "Cap on the tracking hand speed of Eq. (19)", [](auto& p) -> auto& { return p.tracking.max_hand_speed; });
  // The capture (docs/MODEL.md §5.4): one definition, shared with the outcome rules.
  b.integer("capture.rule", "grasp.rule", "0: both hands in contact in one step (the earlier reading); 1: a held grasp",
            [](auto& p) -> auto& { return p.grasp.rule; }, 0, 1);
  b.integer("capture.grasp_frame", "grasp.frame",
            "Both hands touching: they close in relative to 0 the target (the earlier reading), 1 the robot",
            [](auto& p) -> auto& { return p.grasp.frame; }, 0, 1);
  b.real("capture.longest_impact", "s", R::non_negative, "impact.longest_impact",
         "An impact lasting this long is over even if the overlap remains (0: while the overlap lasts)",
         [](auto& p) -> auto& { return p.impact.longest_impact; });
  b.real("capture.release_time", "s", R::non_negative, "impact.release_time",
         "A contact that reopens within this time of its end is the same impact (0: every rising edge)",
         [](auto& p) -> auto& { return p.impact.release_time; });
  b.real("capture.hold_time", "s", R::non_negative, "grasp.hold_time",
         "Both contacts held without a break at least this long (longer than one impact)",
         [](auto& p) -> auto& { return p.grasp.hold_time; });
  b.real("capture.squeeze_speed", "m/s", R::non_negative, "grasp.squeeze_speed",
         "While both hands touch: each closes in towards the target centre at this speed",
         [](auto& p) -> auto& { return p.grasp.squeeze_speed; });
  b.real("capture.max_relative_speed", "m/s", R::positive, "grasp.max_relative_speed",
         "Held: target centre velocity relative to the base frame below this",
         [](auto& p) -> auto& { return p.grasp.max_relative_speed; });
  b.real("capture.max_relative_spin", "rad/s", R::positive, "grasp.max_relative_spin",
         "Held: target spin relative to the base below this", [](auto& p) -> auto& { return p.grasp.max_relative_spin; });
  return b.take();
}

}  // namespace

const ParameterFields<ControllerParameters>& controller_parameter_fields() {
  static const ParameterFields<ControllerParameters> fields = make_fields();
  return fields;
}

}  // namespace dualcap::controller
