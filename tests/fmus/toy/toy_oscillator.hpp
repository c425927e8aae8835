// The toy unit: every kind of variable the layer supports, sample-and-hold of an input, an
// internal plain-data state, and fault injection (toy.fault) to reach the layer's error paths.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "dualcap/fmu/model.hpp"
#include "oscillator.hpp"

namespace dualcap::test {

enum class ToyFault : int {
  none = 0,
  throw_error = 1,   // do_step throws std::runtime_error  -> fmi2Error
  out_of_memory = 2, // do_step throws std::bad_alloc       -> fmi2Fatal
  half_step = 3,     // do_step stops half way             -> fmi2Discard
  terminate = 4,     // half way, and asks to terminate    -> fmi2Discard + fmi2Terminated
};

class ToyOscillator final : public fmu::Model {
 public:
  ToyOscillator();

  void update_initial_outputs() override;
  void exit_initialization() override;
  fmu::StepOutcome do_step(double time, double step) override;
  void reset() override;

 private:
  OscillatorParameters library_parameters() const;
  void publish();

  // Variables (values live here, declared once in the constructor).
  double mass_ = 0, stiffness_ = 0, damping_ = 0, init_x_ = 0, init_v_ = 0;
  int substeps_ = 0, fault_ = 0;
  bool log_steps_ = false;
  std::string label_;
  double force_ = 0;
  int force_scale_ = 0;
  bool hold_ = false;
  double x_ = 0, v_ = 0, energy_ = 0, sampled_force_ = 0;
  int steps_ = 0;
  bool moving_ = false;

  struct Internal {  // the FMU state beyond the variables: no padding, plain data
    double x = 0.0;
    double v = 0.0;
    std::int64_t steps = 0;
  } internal_{};
};

}  // namespace dualcap::test
