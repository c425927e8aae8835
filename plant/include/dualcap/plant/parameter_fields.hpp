// The plant's parameter tables (dualcap/parameter_field.hpp): the robot and the target (Table 1,
// docs/MODEL.md §1), the state at t = 0 (Table 2) and the integrator settings. DualArmPlant
// declares all four; CaptureController, whose model-based control needs the robot, declares the
// robot's.
#pragma once

#include "dualcap/parameter_field.hpp"
#include "dualcap/plant/integrator.hpp"
#include "dualcap/plant/parameters.hpp"
#include "dualcap/plant/state.hpp"

namespace dualcap::plant {

// base.*, arm<k>.shoulder_x/y, arm<k>.link<j>.mass/inertia/length/com_ratio, tip.radius and
// target.radius: the robot and the geometry the other units share.
[[nodiscard]] const ParameterFields<PlantParameters>& robot_parameter_fields();
// target.mass, target.inertia: the target's mass properties, the plant's alone.
[[nodiscard]] const ParameterFields<PlantParameters>& target_inertia_fields();
// init.*: the state at t = 0.
[[nodiscard]] const ParameterFields<InitialConditions>& initial_condition_fields();
// solver.*
[[nodiscard]] const ParameterFields<IntegratorSettings>& integrator_fields();

// The plant FMU's defaults for its initial conditions: Table 2 with V_h = 0.25 m/s and the
// default reading's target offset (docs/MODEL.md §2).
[[nodiscard]] InitialConditions default_initial_conditions();

}  // namespace dualcap::plant
