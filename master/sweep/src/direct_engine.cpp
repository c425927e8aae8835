#include "dualcap/sweep/direct_engine.hpp"

#include "dualcap/plant/robot_model.hpp"

namespace dualcap::sweep {

scenario::RunSummary DirectEngine::run(const RunSpec& spec, RunObserver* observer) {
  spec.validate();
  if (observer == nullptr) return scenario::run_direct(spec.scenario, spec.options);

  const plant::RobotModel model(spec.scenario.plant);
  plant::RobotKinematics kin;  // scratch, filled in place per point
  TrajectoryRow row;
  return scenario::run_direct(spec.scenario, spec.options, [&](const direct::StepSignals& s) {
    model.evaluate(s.state.robot_q(), s.state.robot_qdot(), kin);
    row.time = s.time;
    row.state = s.state;
    row.joints = kin.joints;
    row.base_corners = kin.base_corners;
    for (int k = 0; k < plant::kArms; ++k) {
      row.in_contact[k] = s.contacts[k].in_contact;
      row.normal_force[k] = s.contacts[k].normal_force;
    }
    row.base_distance = s.base_distance;
    row.phase = s.control.sequence.phase;
    row.impacts = s.control.sequence.impacts;
    observer->on_point(scenario::run_signals(s), row);
  });
}

}  // namespace dualcap::sweep
