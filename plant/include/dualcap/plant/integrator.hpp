// Time integration of robot + target over a communication interval with the inputs held
// constant, by SUNDIALS. One instance owns its own SUNContext: instances are independent
// and may run on different threads.
#pragma once

#include <memory>
#include <string>

#include "dualcap/plant/robot_model.hpp"
#include "dualcap/plant/state.hpp"

namespace dualcap::plant {

enum class IntegratorMethod {
  cvode_adams,  // CVODE, Adams-Moulton with functional iteration
  cvode_bdf,    // CVODE, BDF with Newton and a dense linear solver
  arkode_erk,   // ARKODE ERKStep, explicit adaptive Runge-Kutta
};

struct IntegratorSettings {
  // Chosen by measurement (docs/INTEGRATOR.md): the fastest, and the most accurate, on 1 ms
  // communication steps where every step restarts the solver.
  IntegratorMethod method = IntegratorMethod::arkode_erk;
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;
  long max_internal_steps = 100000;  // per advance() call
  // Method order, 0 = the method's default: CVODE its maximum order; ERKStep Bogacki-Shampine
  // 3(2), which is first same as last (docs/INTEGRATOR.md). Otherwise CVODE: maximum order
  // (Adams 1-12, BDF 1-5); ERKStep: ARKODE's default table of that order (2, 3, 4, 5, 6 or 8;
  // 3 is Bogacki-Shampine again, 4 Zonneveld 4(3), the earlier default).
  int order = 0;
  void validate() const;             // throws std::invalid_argument naming the field
};

// Everything needed to continue bit-exactly from a point: the inputs jump at every
// communication point, so the solver restarts there anyway and its history is not state.
struct IntegratorSnapshot {
  double time = 0.0;
  PlantState state;
  PlantInputs inputs;
  double next_step_hint = 0.0;  // initial internal step for the next interval (0 = solver's own)
};

struct AdvanceResult {
  bool ok = true;
  double reached_time = 0.0;  // last time the solution is valid at (== requested end when ok)
  std::string message;        // solver's failure in words when !ok
  long rhs_evaluations = 0;   // during this call
};

// Inputs that depend on the state, evaluated inside every right-hand side call instead of being
// held over the interval: the monolithic reference puts the contact forces inside the ODE with it.
class StateDependentInputs {
 public:
  virtual ~StateDependentInputs() = default;
  // held: what set_inputs() gave; out: what this right-hand side call uses. Must not allocate
  // or throw (it runs inside the solver).
  virtual void evaluate(double time, const PlantState& state, const PlantInputs& held,
                        PlantInputs& out) = 0;
};

class PlantIntegrator {
 public:
  PlantIntegrator(const PlantParameters& params, const IntegratorSettings& settings);
  ~PlantIntegrator();
  PlantIntegrator(const PlantIntegrator&) = delete;
  PlantIntegrator& operator=(const PlantIntegrator&) = delete;
  PlantIntegrator(PlantIntegrator&&) noexcept;
  PlantIntegrator& operator=(PlantIntegrator&&) noexcept;

  // New time and state (finite, else std::invalid_argument); the inputs are kept, the step
  // hint is dropped so that the solver estimates its first step.
  void reset(double time, const PlantState& state);
  void set_inputs(const PlantInputs& inputs);
  // nullptr (the default): inputs held constant over each advance(). The law must outlive its use.
  void set_state_dependent_inputs(StateDependentInputs* law);
  // Integrates from time() to end_time (> time()) with the current inputs; no allocation, no
  // throw. On failure, time() and state() are where the solver last succeeded.
  AdvanceResult advance(double end_time);

  double time() const;
  const PlantState& state() const;
  // The model evaluated at state() (tip poses, H, c). After advance() it is usually the solver's
  // own evaluation at the end of the interval, so publishing outputs costs no second one; else
  // it is computed here. Valid until the next advance(), reset() or restore(); no allocation.
  const RobotKinematics& kinematics();
  const PlantInputs& inputs() const;
  const RobotModel& model() const;

  IntegratorSnapshot snapshot() const;
  void restore(const IntegratorSnapshot& snapshot);  // re-initialises the solver

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Right-hand side of the first-order system y = [q; qdot], for tests and the monolithic reference.
void plant_derivative(const RobotModel& model, const PlantInputs& inputs, const PlantState& state,
                      RobotKinematics& scratch, PlantVector& qddot);

}  // namespace dualcap::plant
