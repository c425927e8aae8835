// Test-only "physics library" for the toy FMU: a damped oscillator m x'' + c x' + k x = F,
// integrated by classical Runge-Kutta. It stands in for plant/contact/controller so that the
// export layer can be tested on its own. Never shipped.
#pragma once

namespace dualcap::test {

struct OscillatorParameters {
  double mass = 1.0;       // kg
  double stiffness = 4.0;  // N/m
  double damping = 0.2;    // N s/m
  int substeps = 10;       // RK4 steps per communication step
  void validate() const;   // std::invalid_argument naming the field, like the real libraries
};

struct OscillatorState {
  double x = 0.0;
  double v = 0.0;
};

OscillatorState advance(const OscillatorParameters& p, const OscillatorState& s, double force,
                        double duration);
double oscillator_energy(const OscillatorParameters& p, const OscillatorState& s);

}  // namespace dualcap::test
