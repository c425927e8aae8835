#include "dualcap/direct/direct_simulation.hpp"

namespace dualcap::direct {

namespace {
const Scenario& validated(const Scenario& s) {
  s.validate();
  return s;
}
}  // namespace

DirectSimulation::DirectSimulation(const Scenario& scenario)
    : scenario_(validated(scenario)),
      base_(scenario.base_geometry()),
      plant_(scenario.plant, scenario.integrator),
      controller_(scenario.plant, scenario.control) {
  plant_.reset(start_time_, scenario_.initial_state());
  sample();
}

void DirectSimulation::sample() {
  const plant::PlantState& x = plant_.state();
  signals_.time = plant_.time();
  signals_.state = x;
  plant_.model().evaluate(x.robot_q(), x.robot_qdot(), kin_);
  const BodyState2 target = x.target();

  Wrench2 on_target;
  for (int k = 0; k < plant::kArms; ++k) {
    signals_.tips[k] = kin_.tips[k].pose_twist;
    const contact::ContactResult& c = signals_.contacts[k] =
        contact::evaluate_tip_contact(scenario_.contact, signals_.tips[k], target);
    inputs_.tip_wrench[k] = c.on_tip;
    on_target.force += c.on_target.force;
    on_target.moment += c.on_target.moment;
    control_in_.in_contact[k] = c.in_contact;
  }
  inputs_.target_wrench = on_target;
  signals_.base_distance = contact::target_base_distance(
      base_, x.q.segment<2>(plant::index::base_x), x.q[plant::index::base_theta], target.position,
      scenario_.plant.target.radius);

  control_in_.q = x.robot_q();
  control_in_.qdot = x.robot_qdot();
  control_in_.target = target;
  signals_.control = controller_.step(control_in_);
  inputs_.joint_torque = signals_.control.joint_torque;
}

plant::AdvanceResult DirectSimulation::step() {
  plant_.set_inputs(inputs_);
  // Communication points as t0 + n h: no drift from summing h.
  const double end = start_time_ + static_cast<double>(steps_ + 1) * scenario_.communication_step;
  plant::AdvanceResult result = plant_.advance(end);
  if (result.ok) {
    ++steps_;
    sample();
  }
  return result;
}

}  // namespace dualcap::direct
