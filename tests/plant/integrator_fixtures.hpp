// Test support: the stepping loop a co-simulation master runs (inputs held over each 1 ms
// communication step) and a torque schedule that excites every joint.
#pragma once

#include <cmath>
#include <type_traits>

#include "dualcap/plant/integrator.hpp"

namespace dualcap::plant::testing {

inline constexpr double kStep = 1e-3;  // s, communication step

// Sinusoidal joint torques, sampled at the start of each step and held over it. The amplitude
// keeps the joint rates within the paper's operating range (up to about 3 rad/s over 10 s).
inline JointVector schedule_torque(double t, double amplitude = 0.015) {
  JointVector tau;
  for (int i = 0; i < kArmDof; ++i) {
    tau[i] = amplitude * std::sin((1.3 + 0.4 * i) * t + 0.7 * i) * (i % 3 == 2 ? 0.3 : 1.0);
  }
  return tau;
}

// The paper's start plus a tumbling, drifting base, so that robot momentum is non-zero.
inline PlantState moving_start(const PlantParameters& p) {
  PlantState s = paper_initial_state(p, 3.0, 0.1);
  s.qdot[index::base_x] += 0.02;
  s.qdot[index::base_y] -= 0.01;
  s.qdot[index::base_theta] += 0.05;
  s.qdot[index::target_x] = 0.01;
  s.qdot[index::target_y] = -0.02;
  return s;
}

// Runs `steps` communication steps from the integrator's current time; returns false on the
// first failed advance(). `observe` sees the integrator after each step, and the step's
// AdvanceResult if it takes one.
template <typename Observer>
bool run_steps(PlantIntegrator& integrator, int steps, bool torques, Observer&& observe) {
  for (int n = 0; n < steps; ++n) {
    PlantInputs in;
    if (torques) in.joint_torque = schedule_torque(integrator.time());
    integrator.set_inputs(in);
    const AdvanceResult r = integrator.advance(integrator.time() + kStep);
    if (!r.ok) return false;
    if constexpr (std::is_invocable_v<Observer, const PlantIntegrator&, const AdvanceResult&>) {
      observe(integrator, r);
    } else {
      observe(integrator);
    }
  }
  return true;
}

inline bool run_steps(PlantIntegrator& integrator, int steps, bool torques) {
  return run_steps(integrator, steps, torques, [](const PlantIntegrator&) {});
}

}  // namespace dualcap::plant::testing
