// ARKODE ERKStep backend: explicit adaptive Runge-Kutta with an embedded error estimate.
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <arkode/arkode_erkstep.h>

#include "ode_solver.hpp"

namespace dualcap::plant::detail {
namespace {

void check_arkode_setup(int flag, const char* call) {
  if (flag != ARK_SUCCESS) {
    throw std::runtime_error(std::string("ARKODE setup failed in ") + call + " (flag " +
                             std::to_string(flag) + ")");
  }
}

struct ErkFree {
  void operator()(void* memory) const { ERKStepFree(&memory); }
};

class ErkSolver final : public OdeSolver {
 public:
  ErkSolver(SUNContext context, N_Vector y, RhsFunction rhs, void* user_data,
            const IntegratorSettings& settings, SolverLog& log)
      : callbacks_{rhs, user_data} {
    memory_.reset(ERKStepCreate(&forward_rhs, 0.0, y, context));
    if (!memory_) throw std::runtime_error("ERKStepCreate failed");
    void* mem = memory_.get();
    check_arkode_setup(ERKStepSetErrHandlerFn(mem, &SolverLog::record, &log), "ERKStepSetErrHandlerFn");
    check_arkode_setup(ERKStepSetUserData(mem, &callbacks_), "ERKStepSetUserData");
    check_arkode_setup(ERKStepSStolerances(mem, settings.relative_tolerance, settings.absolute_tolerance),
                       "ERKStepSStolerances");
    check_arkode_setup(ERKStepSetMaxNumSteps(mem, settings.max_internal_steps), "ERKStepSetMaxNumSteps");
    if (settings.order > 0) {
      check_arkode_setup(ERKStepSetOrder(mem, settings.order), "ERKStepSetOrder");
    } else {
      // Bogacki-Shampine 3(2), first same as last: its last stage is f at the step's end, which
      // the restart at the next communication point reuses for the kinematics. A 1 ms interval
      // costs 4 right-hand sides (3 model evaluations) where Zonneveld 4(3) costs 6 (5), at the
      // same printed accuracy of the coupling (docs/INTEGRATOR.md). Named, not ARKODE's default.
      check_arkode_setup(ERKStepSetTableNum(mem, ARKODE_BOGACKI_SHAMPINE_4_2_3), "ERKStepSetTableNum");
    }
    // No dense output is ever asked for: the steps end on tstop. A linear interpolant needs no
    // right-hand side at the end of each step, where a cubic one costs an extra evaluation.
    check_arkode_setup(ERKStepSetInterpolantDegree(mem, 1), "ERKStepSetInterpolantDegree");
  }

  int restart(double t0, N_Vector y0, double initial_step, double stop_time) override {
    void* mem = memory_.get();
    int flag = ERKStepReInit(mem, &forward_rhs, t0, y0);
    if (flag == ARK_SUCCESS) flag = ERKStepSetInitStep(mem, initial_step);
    if (flag == ARK_SUCCESS) flag = ERKStepSetStopTime(mem, stop_time);
    return flag;
  }

  int evolve(double t_out, N_Vector y, double& reached_time) override {
    return ERKStepEvolve(memory_.get(), t_out, y, &reached_time, ARK_NORMAL);
  }

  double proposed_step() const override {
    double h = 0.0;
    ERKStepGetCurrentStep(memory_.get(), &h);
    return h;
  }

  long rhs_evaluations() const override {
    long evaluations = 0;
    ERKStepGetNumRhsEvals(memory_.get(), &evaluations);
    return evaluations;
  }

  std::string flag_name(int flag) const override {
    const std::unique_ptr<char, decltype(&std::free)> name(ERKStepGetReturnFlagName(flag),
                                                           &std::free);
    return name ? std::string(name.get()) : "ARKODE flag " + std::to_string(flag);
  }

 private:
  CallbackData callbacks_;  // its user_data: declared before memory_, freed after it
  std::unique_ptr<void, ErkFree> memory_;
};

}  // namespace

std::unique_ptr<OdeSolver> make_erk_solver(SUNContext context, N_Vector y, RhsFunction rhs,
                                           void* user_data, const IntegratorSettings& settings,
                                           SolverLog& log) {
  return std::make_unique<ErkSolver>(context, y, rhs, user_data, settings, log);
}

}  // namespace dualcap::plant::detail
