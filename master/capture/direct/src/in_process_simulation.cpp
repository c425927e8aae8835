#include "dualcap/direct/in_process_simulation.hpp"

#include <stdexcept>
#include <string>

#include "dualcap/master/algorithm/sub_steps.hpp"

namespace dualcap::direct {

InProcessSimulation::InProcessSimulation(const Setup& scenario, ContactCoupling coupling)
    : sim_(scenario, coupling), contact_step_(scenario.contact_step) {
  for (std::size_t i = 0; i < kCaptureChannelCount; ++i) {
    const CaptureChannel c = capture_channel(i);
    channels_.push_back({std::string(c.name), c.type, "", i});
  }
  hold_unit_signals();
}

void InProcessSimulation::initialize(double start, double /*stop*/) {
  if (start != 0.0) throw std::invalid_argument("the in-process engine starts at t = 0 (got " + std::to_string(start) + ")");
}

void InProcessSimulation::hold_unit_signals() {
  const StepSignals& s = sim_.signals();
  const auto set = [&](UnitSignal u, double value) { numbers_[unit_channel_index(u)] = value; };
  set(UnitSignal::contact1, s.contacts[0].in_contact ? 1.0 : 0.0);
  set(UnitSignal::contact2, s.contacts[1].in_contact ? 1.0 : 0.0);
  set(UnitSignal::normal_force1, s.contacts[0].normal_force);
  set(UnitSignal::normal_force2, s.contacts[1].normal_force);
  set(UnitSignal::base_distance, s.base_distance);
  set(UnitSignal::phase, static_cast<double>(static_cast<int>(s.control.sequence.phase)));
  set(UnitSignal::impacts1, s.control.sequence.impacts[0]);
  set(UnitSignal::impacts2, s.control.sequence.impacts[1]);
  set(UnitSignal::tracking_arm, s.control.sequence.tracking_arm + 1);  // -1, 0, 1 -> 0 none, 1, 2
  set(UnitSignal::confluence_x, s.control.confluence_point.x());
  set(UnitSignal::confluence_y, s.control.confluence_point.y());
}

bool InProcessSimulation::held_contact() const noexcept {
  return numbers_[unit_channel_index(UnitSignal::contact1)] != 0.0 ||
         numbers_[unit_channel_index(UnitSignal::contact2)] != 0.0;
}

void InProcessSimulation::advance(double to) {
  hold_unit_signals();  // what the contact and the controller computed here, reported after the step
  const plant::AdvanceResult r = sim_.advance(to);
  if (!r.ok) {
    throw std::runtime_error("plant integration failed at t = " + std::to_string(sim_.time()) + " s: " + r.message);
  }
}

void InProcessSimulation::step(double time, double step_size) {
  if (contact_step_ > 0.0 && held_contact()) {
    master::SubSteps(time, step_size, contact_step_).for_each([this](double from, double size) { advance(from + size); });
    return;
  }
  advance(time + step_size);  // the plant FMU's end of step, to the bit
}

master::Sample InProcessSimulation::sample() {
  const plant::PlantState& x = sim_.signals().state;
  for (int i = 0; i < plant::kPlantDof; ++i) {
    numbers_[static_cast<std::size_t>(i)] = x.q[i];
    numbers_[static_cast<std::size_t>(plant::kPlantDof + i)] = x.qdot[i];
  }
  return {channels_, numbers_, {}};
}

}  // namespace dualcap::direct
