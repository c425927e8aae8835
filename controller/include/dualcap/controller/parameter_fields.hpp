// The controller's parameter table (dualcap/parameter_field.hpp): the tracking law (Sec. 4.1,
// Eqs. 10-22), the servo and the capture sequence (Sec. 4.2, docs/MODEL.md §4-5). The robot
// model the control law needs is the plant's table (plant::robot_parameter_fields()).
#pragma once

#include "dualcap/controller/capture_controller.hpp"
#include "dualcap/parameter_field.hpp"

namespace dualcap::controller {

[[nodiscard]] const ParameterFields<ControllerParameters>& controller_parameter_fields();

}  // namespace dualcap::controller
