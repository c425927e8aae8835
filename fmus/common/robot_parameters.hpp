// The robot's mass properties and geometry as FMI parameters, declared the same way (same
// names, same library fields) by DualArmPlant and by CaptureController, whose model-based
// control needs them: a system description can feed both from one set of values.
#pragma once

#include "dualcap/fmu/model.hpp"
#include "dualcap/plant/parameters.hpp"

namespace dualcap::fmus {

class RobotUnit : public fmu::Model {
 protected:
  using fmu::Model::Model;

  // base.*, arm<k>.shoulder_x/y, arm<k>.link<j>.mass/inertia/length/com_ratio, tip.radius;
  // target.mass/inertia when with_target_inertia, and target.radius. Values live in `p`.
  void declare_plant_parameters(plant::PlantParameters& p, bool with_target_inertia);
};

}  // namespace dualcap::fmus
