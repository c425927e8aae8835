// The plant, contact and controller libraries coupled in-process, with the same sample-and-hold
// and the same Gauss-Seidel order as the co-simulation of the three FMUs (NOTES.md §6): at each
// communication point the contact and the controller sample the plant's state, then the plant
// integrates over the step with their outputs held. This is the "direct path" baseline.
#pragma once

#include <array>
#include <cstdint>

#include "dualcap/direct/scenario.hpp"

namespace dualcap::direct {

// What the three parts see and produce at one communication point.
struct StepSignals {
  double time = 0.0;
  plant::PlantState state;
  std::array<BodyState2, 2> tips{};
  std::array<contact::ContactResult, 2> contacts{};
  double base_distance = 0.0;  // target disc to base rectangle, m
  controller::ControllerOutputs control;
};

class DirectSimulation {
 public:
  explicit DirectSimulation(const Scenario& scenario);

  // Signals at the current communication point (contact and controller already sampled).
  const StepSignals& signals() const { return signals_; }
  double time() const { return signals_.time; }
  std::int64_t steps_taken() const { return steps_; }

  // One communication step t_n -> t_{n+1} = t_0 + (n+1) h. Returns the plant's result; on
  // failure the simulation stays at t_n.
  plant::AdvanceResult step();

 private:
  void sample();  // contact + controller at the plant's current state

  Scenario scenario_;
  contact::BaseGeometry base_;
  plant::PlantIntegrator plant_;
  controller::CaptureController controller_;
  plant::RobotKinematics kin_;
  plant::PlantInputs inputs_;
  controller::ControllerInputs control_in_;
  StepSignals signals_;
  double start_time_ = 0.0;
  std::int64_t steps_ = 0;
};

}  // namespace dualcap::direct
