#include <cstddef>
#include <memory>

#include "dualcap/plant/robot_model.hpp"
#include "dualcap/scenario/capture_run.hpp"

namespace dualcap::scenario {

static_assert(TrajectoryRow::kCoordinates == plant::kPlantDof);
static_assert(TrajectoryRow::kArms == plant::kArms && TrajectoryRow::kArmPoints == plant::kLinksPerArm + 1);

PointObserver trajectory_points(const plant::PlantParameters& plant, RunObserver* observer) {
  if (observer == nullptr) return {};
  // Made once per run; each point fills them in place (no allocation per point).
  struct Scratch {
    plant::RobotModel model;
    plant::RobotKinematics kin;
    TrajectoryRow row;
  };
  auto scratch = std::make_shared<Scratch>(Scratch{plant::RobotModel(plant), {}, {}});
  return [scratch, observer](const CapturePoint& p) {
    Scratch& s = *scratch;
    s.model.evaluate(p.state.robot_q(), p.state.robot_qdot(), s.kin);
    TrajectoryRow& row = s.row;
    row.time = p.signals.outcome.time;
    for (int i = 0; i < TrajectoryRow::kCoordinates; ++i) {
      row.q[i] = p.state.q[i];
      row.qdot[i] = p.state.qdot[i];
    }
    for (int k = 0; k < TrajectoryRow::kArms; ++k) {
      for (int j = 0; j < TrajectoryRow::kArmPoints; ++j) row.joints[k][j] = {s.kin.joints[k][j].x(), s.kin.joints[k][j].y()};
    }
    for (std::size_t c = 0; c < row.base_corners.size(); ++c) {
      row.base_corners[c] = {s.kin.base_corners[c].x(), s.kin.base_corners[c].y()};
    }
    row.in_contact = p.signals.outcome.in_contact;
    row.normal_force = p.signals.normal_force;
    row.base_distance = p.signals.outcome.base_distance;
    row.phase = static_cast<int>(p.phase);
    row.impacts = p.signals.impacts;
    observer->on_point(row);
  };
}

}  // namespace dualcap::scenario
