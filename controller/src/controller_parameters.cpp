// Validation of the controller's parameters; kept apart from the controller so that the
// sequence and tracking tests need no robot model.
#include "dualcap/controller/capture_controller.hpp"
#include "dualcap/field_checks.hpp"

namespace dualcap::controller {

void ControllerParameters::validate() const {
  try {
    tracking.validate();
  } catch (const FieldError& e) {
    throw e.prefixed("tracking.");
  }
  grasp.validate();
  impact.validate();
  using namespace checks;
  require_non_negative("", "approach_speed", approach_speed);
  require_positive("", "joint_rate_gain", joint_rate_gain);
  require_non_negative("", "hold_stiffness", hold_stiffness);
  require_non_negative("", "hold_engage_speed", hold_engage_speed);
  require_positive("", "max_joint_torque", max_joint_torque);
  require_non_negative("", "singularity_damping", singularity_damping);
  require_non_negative("", "manipulability_threshold", manipulability_threshold);
}

}  // namespace dualcap::controller
