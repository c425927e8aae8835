// The plant, contact and controller libraries coupled in-process, with the same sample-and-hold
// and the same Gauss-Seidel order as the co-simulation of the three FMUs (docs/MODEL.md §6): at each
// communication point the contact and the controller sample the plant's state, then the plant
// integrates over the step with their outputs held. This is the "direct path" baseline.
#pragma once

#include <array>

#include "dualcap/direct/contact_coupling.hpp"
#include "dualcap/direct/setup.hpp"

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
  explicit DirectSimulation(const Setup& scenario,
                            ContactCoupling coupling = ContactCoupling::sampled);
  DirectSimulation(const DirectSimulation&) = delete;  // the plant holds a pointer to contact_law_
  DirectSimulation& operator=(const DirectSimulation&) = delete;

  // Signals at the current communication point (contact and controller already sampled).
  const StepSignals& signals() const { return signals_; }
  double time() const { return signals_.time; }

  // Integrates the plant to `to` with the contact and controller outputs of the current point
  // held, then samples them at the new point. The step's length and any refinement are the
  // caller's (InProcessSimulation). On failure the signals stay those of the current point.
  plant::AdvanceResult advance(double to);

 private:
  void sample();  // contact + controller at the plant's current state

  // Contact inside the ODE: both tips' contact wrenches from the state the solver is at.
  class ContactLaw final : public plant::StateDependentInputs {
   public:
    explicit ContactLaw(const DirectSimulation& sim) : sim_(sim) {}
    void evaluate(double time, const plant::PlantState& state, const plant::PlantInputs& held,
                  plant::PlantInputs& out) override;

   private:
    const DirectSimulation& sim_;
    plant::RobotKinematics kin_;
  };

  // Both tips against the target at a state: wrenches into `inputs`, results into `results`.
  void evaluate_contacts(const plant::PlantState& x, const plant::RobotKinematics& kin,
                         plant::PlantInputs& inputs,
                         std::array<contact::ContactResult, 2>& results) const;

  Setup scenario_;
  contact::BaseGeometry base_;
  plant::PlantIntegrator plant_;
  controller::CaptureController controller_;
  ContactLaw contact_law_{*this};
  plant::PlantInputs inputs_;
  controller::ControllerInputs control_in_;
  StepSignals signals_;
};

}  // namespace dualcap::direct
