// CVODE backends: Adams-Moulton with fixed-point (functional) iteration, and BDF with Newton
// iteration on a dense direct linear solver (difference-quotient jacobian).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "ode_solver.hpp"
#include "sundials_handles.hpp"

namespace dualcap::plant::detail {
namespace {

void check_cvode_setup(int flag, const char* call) {
  if (flag != CV_SUCCESS) {
    throw std::runtime_error(std::string("CVODE setup failed in ") + call + " (flag " +
                             std::to_string(flag) + ")");
  }
}

struct CvodeFree {
  void operator()(void* memory) const { CVodeFree(&memory); }
};

// What CVODE's callbacks reach through its user_data (a CallbackData): the plant's right-hand
// side, and what the jacobian needs of the integrator.
struct Callbacks : CallbackData {
  void* memory = nullptr;
  N_Vector weights = nullptr;  // error weights, fetched for the difference increments
};

// Forward-difference jacobian, column by column with CVODE's own increments. CVODE's built-in
// version allocates a vector header on every call; this one works in the scratch vectors.
int difference_jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* self,
                        N_Vector perturbed, N_Vector f_perturbed, N_Vector /*unused*/) {
  const auto& c = static_cast<const Callbacks&>(*static_cast<const CallbackData*>(self));
  CVodeGetErrWeights(c.memory, c.weights);
  double h = 0.0;
  CVodeGetCurrentStep(c.memory, &h);
  const double uround = std::numeric_limits<double>::epsilon();
  const double srur = std::sqrt(uround);
  const sunindextype n = N_VGetLength(y);
  const double f_norm = N_VWrmsNorm(fy, c.weights);
  const double min_increment =
      f_norm != 0.0 ? 1000.0 * std::abs(h) * uround * static_cast<double>(n) * f_norm : 1.0;
  N_VScale(1.0, y, perturbed);
  double* yp = N_VGetArrayPointer(perturbed);
  const double* w = N_VGetArrayPointer(c.weights);
  const double* f0 = N_VGetArrayPointer(fy);
  const double* f1 = N_VGetArrayPointer(f_perturbed);
  for (sunindextype j = 0; j < n; ++j) {
    const double yj = yp[j];
    const double increment = std::max(srur * std::abs(yj), min_increment / w[j]);
    yp[j] = yj + increment;
    const int flag = c.rhs(t, perturbed, f_perturbed, c.rhs_data);
    yp[j] = yj;
    if (flag != 0) return flag;
    double* column = SUNDenseMatrix_Column(jacobian, j);
    for (sunindextype i = 0; i < n; ++i) column[i] = (f1[i] - f0[i]) / increment;
  }
  return 0;
}

class CvodeSolver final : public OdeSolver {
 public:
  CvodeSolver(SUNContext context, N_Vector y, RhsFunction rhs, void* user_data,
              const IntegratorSettings& settings, SolverLog& log)
      : weights_(N_VClone(y)) {
    if (!weights_) throw std::runtime_error("N_VClone failed");
    callbacks_.rhs = rhs;
    callbacks_.rhs_data = user_data;
    callbacks_.weights = weights_.get();
    const bool adams = settings.method == IntegratorMethod::cvode_adams;
    memory_.reset(CVodeCreate(adams ? CV_ADAMS : CV_BDF, context));
    if (!memory_) throw std::runtime_error("CVodeCreate failed");
    void* mem = memory_.get();
    callbacks_.memory = mem;
    check_cvode_setup(CVodeSetErrHandlerFn(mem, &SolverLog::record, &log), "CVodeSetErrHandlerFn");
    check_cvode_setup(CVodeInit(mem, &forward_rhs, 0.0, y), "CVodeInit");
    check_cvode_setup(CVodeSetUserData(mem, static_cast<CallbackData*>(&callbacks_)), "CVodeSetUserData");
    check_cvode_setup(CVodeSStolerances(mem, settings.relative_tolerance, settings.absolute_tolerance),
                      "CVodeSStolerances");
    check_cvode_setup(CVodeSetMaxNumSteps(mem, settings.max_internal_steps), "CVodeSetMaxNumSteps");
    if (settings.order > 0) check_cvode_setup(CVodeSetMaxOrd(mem, settings.order), "CVodeSetMaxOrd");
    if (adams) {
      nonlinear_solver_.reset(SUNNonlinSol_FixedPoint(y, 0, context));
      if (!nonlinear_solver_) throw std::runtime_error("SUNNonlinSol_FixedPoint failed");
      check_cvode_setup(CVodeSetNonlinearSolver(mem, nonlinear_solver_.get()), "CVodeSetNonlinearSolver");
    } else {
      const sunindextype n = N_VGetLength(y);
      matrix_.reset(SUNDenseMatrix(n, n, context));
      if (!matrix_) throw std::runtime_error("SUNDenseMatrix failed");
      linear_solver_.reset(SUNLinSol_Dense(y, matrix_.get(), context));
      if (!linear_solver_) throw std::runtime_error("SUNLinSol_Dense failed");
      check_cvode_setup(CVodeSetLinearSolver(mem, linear_solver_.get(), matrix_.get()),
                  "CVodeSetLinearSolver");
      check_cvode_setup(CVodeSetJacFn(mem, &difference_jacobian), "CVodeSetJacFn");
    }
  }

  int restart(double t0, N_Vector y0, double initial_step, double stop_time) override {
    void* mem = memory_.get();
    int flag = CVodeReInit(mem, t0, y0);
    if (flag == CV_SUCCESS) flag = CVodeSetInitStep(mem, initial_step);
    if (flag == CV_SUCCESS) flag = CVodeSetStopTime(mem, stop_time);
    return flag;
  }

  int evolve(double t_out, N_Vector y, double& reached_time) override {
    return CVode(memory_.get(), t_out, y, &reached_time, CV_NORMAL);
  }

  double proposed_step() const override {
    double h = 0.0;
    CVodeGetCurrentStep(memory_.get(), &h);
    return h;
  }

  long rhs_evaluations() const override {
    long integration = 0;
    long jacobian = 0;
    CVodeGetNumRhsEvals(memory_.get(), &integration);
    if (linear_solver_) CVodeGetNumJacEvals(memory_.get(), &jacobian);
    return integration + jacobian * N_VGetLength(weights_.get());
  }

  std::string flag_name(int flag) const override {
    const std::unique_ptr<char, decltype(&std::free)> name(CVodeGetReturnFlagName(flag),
                                                           &std::free);
    return name ? std::string(name.get()) : "CVODE flag " + std::to_string(flag);
  }

 private:
  // Freed in reverse order: the integrator memory before the solvers it points to.
  VectorHandle weights_;
  Callbacks callbacks_;
  MatrixHandle matrix_;
  LinearSolverHandle linear_solver_;
  NonlinearSolverHandle nonlinear_solver_;
  std::unique_ptr<void, CvodeFree> memory_;
};

}  // namespace

std::unique_ptr<OdeSolver> make_cvode_solver(SUNContext context, N_Vector y, RhsFunction rhs,
                                             void* user_data, const IntegratorSettings& settings,
                                             SolverLog& log) {
  return std::make_unique<CvodeSolver>(context, y, rhs, user_data, settings, log);
}

}  // namespace dualcap::plant::detail
