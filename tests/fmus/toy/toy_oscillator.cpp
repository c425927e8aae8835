#include "toy_oscillator.hpp"

#include <cmath>
#include <new>
#include <stdexcept>

namespace dualcap::test {

using fmu::Check;
using fmu::Variability;

ToyOscillator::ToyOscillator()
    : Model({.model_name = "ToyOscillator",
             .model_identifier = "ToyOscillator",
             .description = "Test-only damped oscillator for the FMI export layer",
             .default_experiment = {.start_time = 0.0, .stop_time = 10.0, .tolerance = 1e-6,
                                    .step_size = 0.01}}) {
  parameter("toy.mass", mass_, 1.0, "kg", "Mass").check(Check::positive).library_field("mass");
  // Only the library checks the stiffness: exercises the mapping of its message to our name.
  parameter("toy.stiffness", stiffness_, 4.0, "N/m", "Spring stiffness").library_field("stiffness");
  parameter("toy.damping", damping_, 0.2, "N.s/m", "Viscous damping")
      .check(Check::non_negative)
      .library_field("damping");
  parameter("toy.substeps", substeps_, 10, "RK4 steps per communication step")
      .min(1)
      .max(1000)
      .library_field("substeps");
  parameter("toy.fault", fault_, 0, "Fault injection: 0 none, 1 error, 2 out of memory, 3 half step, 4 terminate")
      .min(0)
      .max(4);
  parameter("toy.log_steps", log_steps_, false, "Log every step under logEvents");
  parameter("toy.label", label_, "toy", "A string parameter");
  parameter("init.x", init_x_, 1.0, "m", "Initial position");
  parameter("init.v", init_v_, 0.0, "m/s", "Initial velocity");
  const auto force = input("force", force_, 0.0, "N", "External force, sampled at the start of each step");
  const auto scale = input("force_scale", force_scale_, 1, "Integer factor on the force");
  const auto hold = input("hold", hold_, false, "True: the force is ignored");
  output("x", x_, "m", "Position");
  output("v", v_, "m/s", "Velocity");
  output("energy", energy_, "J", "Kinetic plus spring energy");
  output("sampled_force", sampled_force_, "N", "Force applied over the last step (sample and hold)")
      .variability(Variability::discrete)
      .depends_on({force, scale, hold});
  output("steps", steps_, "Number of completed steps");
  output("moving", moving_, "True while |v| > 1e-3 m/s");
  bind_internal_state(internal_);
}

OscillatorParameters ToyOscillator::library_parameters() const {
  return {.mass = mass_, .stiffness = stiffness_, .damping = damping_, .substeps = substeps_};
}

void ToyOscillator::publish() {
  x_ = internal_.x;
  v_ = internal_.v;
  energy_ = oscillator_energy(library_parameters(), {internal_.x, internal_.v});
  steps_ = static_cast<int>(internal_.steps);
  moving_ = std::abs(internal_.v) > 1e-3;
}

void ToyOscillator::update_initial_outputs() {
  library_parameters().validate();
  internal_ = {init_x_, init_v_, 0};
  sampled_force_ = hold_ ? 0.0 : force_ * force_scale_;
  publish();
}

void ToyOscillator::exit_initialization() { update_initial_outputs(); }

fmu::StepOutcome ToyOscillator::do_step(double time, double step) {
  const auto fault = static_cast<ToyFault>(fault_);
  if (fault == ToyFault::throw_error) throw std::runtime_error("toy fault: the step failed");
  if (fault == ToyFault::out_of_memory) throw std::bad_alloc();
  sampled_force_ = hold_ ? 0.0 : force_ * force_scale_;  // sample, then hold over the step
  const bool partial = fault == ToyFault::half_step || fault == ToyFault::terminate;
  const double duration = partial ? 0.5 * step : step;
  const OscillatorState next =
      advance(library_parameters(), {internal_.x, internal_.v}, sampled_force_, duration);
  internal_.x = next.x;
  internal_.v = next.v;
  ++internal_.steps;
  publish();
  if (log_steps_ && logging(fmu::LogCategory::events)) {
    log(fmu::LogCategory::events, "step " + std::to_string(internal_.steps) + " to t = " +
                                      std::to_string(time + duration) + " (100% done)");
  }
  if (partial) {
    return fmu::StepOutcome::partial(time + duration, "toy fault: half step",
                                     fault == ToyFault::terminate);
  }
  return fmu::StepOutcome::complete(time + step);
}

void ToyOscillator::reset() { internal_ = {}; }

}  // namespace dualcap::test
