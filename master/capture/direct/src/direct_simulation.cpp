#include "dualcap/direct/direct_simulation.hpp"

namespace dualcap::direct {

namespace {
const Setup& validated(const Setup& s) {
  s.validate();
  return s;
}
}  // namespace

DirectSimulation::DirectSimulation(const Setup& scenario, ContactCoupling coupling)
    : scenario_(validated(scenario)),
      base_(scenario.base_geometry()),
      plant_(scenario.plant, scenario.integrator),
      controller_(scenario.plant, scenario.control) {
  plant_.reset(0.0, scenario_.initial_state());
  if (coupling == ContactCoupling::continuous) plant_.set_state_dependent_inputs(&contact_law_);
  sample();
}

void DirectSimulation::evaluate_contacts(const plant::PlantState& x, const plant::RobotKinematics& kin,
                                         plant::PlantInputs& inputs,
                                         std::array<contact::ContactResult, 2>& results) const {
  const BodyState2 target = x.target();
  inputs.target_wrench = {};
  for (int k = 0; k < plant::kArms; ++k) {
    results[k] = contact::evaluate_tip_contact(scenario_.contact, kin.tips[k].pose_twist, target);
    inputs.tip_wrench[k] = results[k].on_tip;
    inputs.target_wrench.force += results[k].on_target.force;
    inputs.target_wrench.moment += results[k].on_target.moment;
  }
}

void DirectSimulation::ContactLaw::evaluate(double /*time*/, const plant::PlantState& state,
                                            const plant::PlantInputs& held,
                                            plant::PlantInputs& out) {
  sim_.plant_.model().evaluate(state.robot_q(), state.robot_qdot(), kin_);
  std::array<contact::ContactResult, 2> unused;
  out.joint_torque = held.joint_torque;
  sim_.evaluate_contacts(state, kin_, out, unused);
}

void DirectSimulation::sample() {
  const plant::PlantState& x = plant_.state();
  signals_.time = plant_.time();
  signals_.state = x;
  // The plant's own evaluation at this state (its solver's last one, or a fresh one after a
  // reset): the same bits as evaluating again, one model evaluation less per step.
  const plant::RobotKinematics& kin = plant_.kinematics();
  const BodyState2 target = x.target();
  evaluate_contacts(x, kin, inputs_, signals_.contacts);
  for (int k = 0; k < plant::kArms; ++k) {
    signals_.tips[k] = kin.tips[k].pose_twist;
    control_in_.in_contact[k] = signals_.contacts[k].in_contact;
  }
  signals_.base_distance = contact::target_base_distance(
      base_, x.q.segment<2>(plant::index::base_x), x.q[plant::index::base_theta], target.position,
      scenario_.plant.target.radius);

  control_in_.q = x.robot_q();
  control_in_.qdot = x.robot_qdot();
  control_in_.target = target;
  control_in_.time = signals_.time;
  // The controller reads the model at the same state: the plant's evaluation serves it too.
  signals_.control = controller_.step(control_in_, kin);
  inputs_.joint_torque = signals_.control.joint_torque;
}

plant::AdvanceResult DirectSimulation::advance(double to) {
  plant_.set_inputs(inputs_);
  plant::AdvanceResult result = plant_.advance(to);
  if (result.ok) sample();
  return result;
}

}  // namespace dualcap::direct
