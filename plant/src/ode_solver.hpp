// Internal: one SUNDIALS time stepper behind a small interface, so that PlantIntegrator does
// not care which package integrates.
#pragma once

#include <array>
#include <memory>
#include <string>

#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

#include "dualcap/plant/integrator.hpp"
#include "vector_ops.hpp"

namespace dualcap::plant::detail {

// The last message SUNDIALS reported. It is written from the solver's error handler, on the
// stepping path, so it copies into fixed storage instead of allocating; installing it also
// keeps SUNDIALS from printing to stderr.
class SolverLog {
 public:
  void clear() {
    text_[0] = '\0';
    code_ = 0;
  }
  const char* text() const { return text_.data(); }
  // Matches CVErrHandlerFn and ARKErrHandlerFn; `self` is the SolverLog.
  static void record(int error_code, const char* module, const char* function, char* message,
                     void* self);

 private:
  std::array<char, 512> text_{};
  int code_ = 0;
};

using RhsFunction = int (*)(double t, N_Vector y, N_Vector ydot, void* user_data);

// What a stepper's callbacks reach through its user_data: the plant's right-hand side with its
// own data.
struct CallbackData {
  RhsFunction rhs = nullptr;
  void* rhs_data = nullptr;
};

inline int forward_rhs(double t, N_Vector y, N_Vector ydot, void* callback_data) {
  const auto& c = *static_cast<const CallbackData*>(callback_data);
  return c.rhs(t, y, ydot, c.rhs_data);
}

class OdeSolver {
 public:
  virtual ~OdeSolver() = default;
  // Starts afresh at (t0, y0): the inputs jumped, so no history is valid. initial_step = 0 lets
  // the solver estimate it. The solver never steps past stop_time.
  virtual int restart(double t0, N_Vector y0, double initial_step, double stop_time) = 0;
  // Integrates to t_out; y receives the solution at reached_time. Negative flag = failure.
  virtual int evolve(double t_out, N_Vector y, double& reached_time) = 0;
  virtual double proposed_step() const = 0;           // what the step controller would try next
  // Since the last restart, jacobian differencing included: ReInit zeroes the counts (CVODE
  // those of its linear solver in the first evolve after it, so nothing is read before that).
  virtual long rhs_evaluations() const = 0;
  virtual std::string flag_name(int flag) const = 0;  // failure path only: allocates
};

// y is the template vector (its size and context); log must outlive the solver.
std::unique_ptr<OdeSolver> make_cvode_solver(SUNContext context, N_Vector y, RhsFunction rhs,
                                             void* user_data, const IntegratorSettings& settings,
                                             SolverLog& log);
std::unique_ptr<OdeSolver> make_erk_solver(SUNContext context, N_Vector y, RhsFunction rhs,
                                           void* user_data, const IntegratorSettings& settings,
                                           SolverLog& log);

}  // namespace dualcap::plant::detail
