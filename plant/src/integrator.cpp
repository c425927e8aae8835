#include "dualcap/plant/integrator.hpp"

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nvector/nvector_serial.h>

#include "dualcap/field_checks.hpp"
#include "model_evaluation.hpp"
#include "ode_solver.hpp"
#include "sundials_handles.hpp"
#include "vector_ops.hpp"

namespace dualcap::plant {
namespace {

constexpr int kStateSize = 2 * kPlantDof;  // y = [q; qdot]

using checks::reject;

bool valid_order(IntegratorMethod method, int order) {
  if (order == 0) return true;
  switch (method) {
    case IntegratorMethod::cvode_adams: return order >= 1 && order <= 12;
    case IntegratorMethod::cvode_bdf: return order >= 1 && order <= 5;
    case IntegratorMethod::arkode_erk: return order >= 2 && order <= 8 && order != 7;
  }
  return false;
}

// What the right-hand side needs, reachable through SUNDIALS' user_data pointer.
struct RhsContext {
  const RobotModel* model = nullptr;
  const PlantInputs* inputs = nullptr;
  StateDependentInputs* law = nullptr;  // optional: inputs as a function of the state
  PlantInputs law_inputs;               // scratch: what the law gives
  PlantState state;  // scratch: y unpacked
  PlantVector qddot = PlantVector::Zero();

  // The model evaluated at the robot's (q, qdot) of the last request. ERKStep evaluates the
  // right-hand side at the end of every interval (its fn for a next internal step) with the old
  // inputs; the outputs published at the communication point need the model at that state, and
  // the restart there evaluates the right-hand side again with the new inputs. The kinematics
  // are the same bits each time, only the accelerations differ: one evaluation serves all three,
  // and one factor of its H the two solves. A right-hand side needs only H, c and the tip
  // jacobians; what else the outputs read is completed from the kept chain when they ask.
  const RobotKinematics& dynamics_at(const RobotVector& q, const RobotVector& qdot) {
    if (!kinematics_valid || !same_bits(q, kinematics_q) || !same_bits(qdot, kinematics_qdot)) {
      detail::evaluate_dynamics(model->parameters(), q, qdot, chain, kinematics);
      factor = model->factor_mass_matrix(kinematics);
      kinematics_q = q;
      kinematics_qdot = qdot;
      kinematics_valid = true;
      kinematics_complete = false;
    }
    return kinematics;
  }
  const RobotKinematics& kinematics_at(const RobotVector& q, const RobotVector& qdot) {
    dynamics_at(q, qdot);
    if (!kinematics_complete) {
      detail::complete_kinematics(model->parameters(), chain, qdot, kinematics);
      kinematics_complete = true;
    }
    return kinematics;
  }
  static bool same_bits(const RobotVector& a, const RobotVector& b) {
    return std::memcmp(a.data(), b.data(), sizeof(double) * kRobotDof) == 0;
  }
  detail::Chain chain;  // of the kinematics below
  RobotKinematics kinematics;
  MassMatrixFactor factor;  // of kinematics.mass_matrix
  RobotVector kinematics_q = RobotVector::Zero();
  RobotVector kinematics_qdot = RobotVector::Zero();
  bool kinematics_valid = false;
  bool kinematics_complete = false;
};

// Eq. (1) for the robot and the free target, the kinematics at the state given.
void plant_accelerations(const RobotModel& model, const PlantInputs& inputs,
                         const RobotKinematics& kin, const MassMatrixFactor& factor,
                         PlantVector& qddot) {
  qddot.head<kRobotDof>() =
      model.forward_dynamics(kin, factor, inputs.joint_torque, inputs.tip_wrench);
  qddot.tail<3>() = target_acceleration(model.parameters().target, inputs.target_wrench);
}

int plant_rhs(double t, N_Vector y, N_Vector ydot, void* user_data) {
  auto& ctx = *static_cast<RhsContext*>(user_data);
  // The steppers' vectors are clones of the serial y: their data without a call through the ops.
  const Eigen::Map<const Eigen::Matrix<double, kStateSize, 1>> in(NV_DATA_S(y));
  ctx.state.q = in.head<kPlantDof>();
  ctx.state.qdot = in.tail<kPlantDof>();
  const PlantInputs* inputs = ctx.inputs;
  if (ctx.law != nullptr) {
    ctx.law->evaluate(t, ctx.state, *ctx.inputs, ctx.law_inputs);
    inputs = &ctx.law_inputs;
  }
  const RobotKinematics& kin = ctx.dynamics_at(ctx.state.robot_q(), ctx.state.robot_qdot());
  plant_accelerations(*ctx.model, *inputs, kin, ctx.factor, ctx.qddot);
  Eigen::Map<Eigen::Matrix<double, kStateSize, 1>> out(NV_DATA_S(ydot));
  out.head<kPlantDof>() = ctx.state.qdot;
  out.tail<kPlantDof>() = ctx.qddot;
  // Recoverable error: the solver retries with a smaller step and reports if that cannot help.
  return ctx.qddot.allFinite() ? 0 : 1;
}

void check_finite_state(const char* name, const PlantState& state) {
  for (int i = 0; i < kPlantDof; ++i) {
    if (!std::isfinite(state.q[i])) {
      reject(std::string(name) + ".q[" + std::to_string(i) + "]", "finite", state.q[i]);
    }
    if (!std::isfinite(state.qdot[i])) {
      reject(std::string(name) + ".qdot[" + std::to_string(i) + "]", "finite", state.qdot[i]);
    }
  }
}

}  // namespace

void IntegratorSettings::validate() const {
  if (!std::isfinite(relative_tolerance) || relative_tolerance <= 0.0) {
    reject("relative_tolerance", "finite and > 0", relative_tolerance);
  }
  if (!std::isfinite(absolute_tolerance) || absolute_tolerance <= 0.0) {
    reject("absolute_tolerance", "finite and > 0", absolute_tolerance);
  }
  if (max_internal_steps <= 0) {
    reject("max_internal_steps", "> 0", static_cast<double>(max_internal_steps));
  }
  if (method != IntegratorMethod::cvode_adams && method != IntegratorMethod::cvode_bdf &&
      method != IntegratorMethod::arkode_erk) {
    reject("method", "one of cvode_adams, cvode_bdf, arkode_erk",
                 static_cast<double>(method));
  }
  if (!valid_order(method, order)) {
    reject("order", "0 or an order the method offers (Adams 1-12, BDF 1-5, ERK 2-6, 8)",
                 order);
  }
}

void plant_derivative(const RobotModel& model, const PlantInputs& inputs, const PlantState& state,
                      RobotKinematics& scratch, PlantVector& qddot) {
  const RobotVector q = state.robot_q();
  const RobotVector qdot = state.robot_qdot();
  model.evaluate(q, qdot, scratch);
  plant_accelerations(model, inputs, scratch, model.factor_mass_matrix(scratch), qddot);
}

struct PlantIntegrator::Impl {
  Impl(const PlantParameters& params, const IntegratorSettings& s) : model(params), settings(s) {
    settings.validate();
    rhs.model = &model;
    rhs.inputs = &inputs;
    SUNContext raw = nullptr;
    if (SUNContext_Create(nullptr, &raw) != 0 || raw == nullptr) {
      throw std::runtime_error("SUNContext_Create failed");
    }
    context.reset(raw);
    y.reset(N_VNew_Serial(kStateSize, context.get()));
    if (!y) throw std::runtime_error("N_VNew_Serial failed");
    detail::install_fast_serial_ops(y.get());  // before the solvers clone y
    N_VConst(0.0, y.get());
    solver =
        settings.method == IntegratorMethod::arkode_erk
            ? detail::make_erk_solver(context.get(), y.get(), &plant_rhs, &rhs, settings, log)
            : detail::make_cvode_solver(context.get(), y.get(), &plant_rhs, &rhs, settings, log);
  }

  void load_y() {
    Eigen::Map<Eigen::Matrix<double, kStateSize, 1>> v(NV_DATA_S(y.get()));
    v.head<kPlantDof>() = state.q;
    v.tail<kPlantDof>() = state.qdot;
  }
  void store_y() {
    const Eigen::Map<const Eigen::Matrix<double, kStateSize, 1>> v(NV_DATA_S(y.get()));
    state.q = v.head<kPlantDof>();
    state.qdot = v.tail<kPlantDof>();
  }

  RobotModel model;
  IntegratorSettings settings;
  double time = 0.0;
  PlantState state;
  PlantInputs inputs;
  double next_step_hint = 0.0;
  RhsContext rhs;
  detail::SolverLog log;
  // Declared in the order of creation: destroyed solver first, context last.
  detail::ContextHandle context;
  detail::VectorHandle y;
  std::unique_ptr<detail::OdeSolver> solver;
};

PlantIntegrator::PlantIntegrator(const PlantParameters& params, const IntegratorSettings& settings)
    : impl_(std::make_unique<Impl>(params, settings)) {}
PlantIntegrator::~PlantIntegrator() = default;
PlantIntegrator::PlantIntegrator(PlantIntegrator&&) noexcept = default;
PlantIntegrator& PlantIntegrator::operator=(PlantIntegrator&&) noexcept = default;

void PlantIntegrator::reset(double time, const PlantState& state) {
  if (!std::isfinite(time)) reject("time", "finite", time);
  check_finite_state("state", state);
  impl_->time = time;
  impl_->state = state;
  impl_->next_step_hint = 0.0;
}

void PlantIntegrator::set_inputs(const PlantInputs& inputs) { impl_->inputs = inputs; }
void PlantIntegrator::set_state_dependent_inputs(StateDependentInputs* law) { impl_->rhs.law = law; }

AdvanceResult PlantIntegrator::advance(double end_time) {
  Impl& m = *impl_;
  AdvanceResult result;
  result.reached_time = m.time;
  if (!(end_time > m.time)) {
    result.ok = false;
    std::ostringstream text;
    text.precision(17);
    text << "advance: end_time must be > time() (got end_time " << end_time << ", time " << m.time
         << ")";
    result.message = text.str();
    return result;
  }

  m.log.clear();
  m.load_y();
  int flag = m.solver->restart(m.time, m.y.get(), m.next_step_hint, end_time);
  double reached = m.time;
  if (flag >= 0) flag = m.solver->evolve(end_time, m.y.get(), reached);
  result.rhs_evaluations = m.solver->rhs_evaluations();

  if (flag < 0) {
    result.ok = false;
    result.message = m.solver->flag_name(flag) + " - " + m.log.text();
    // The solver leaves y at the last step it completed; keep that if it is usable.
    if (std::isfinite(reached) && reached > m.time) {
      const PlantState before = m.state;
      m.store_y();
      if (m.state.q.allFinite() && m.state.qdot.allFinite()) {
        m.time = reached;
      } else {
        m.state = before;
      }
    }
    result.reached_time = m.time;
    return result;
  }

  m.store_y();
  m.time = end_time;  // reached == tstop; take the requested value so communication points match
  m.next_step_hint = m.solver->proposed_step();
  result.reached_time = m.time;
  return result;
}

double PlantIntegrator::time() const { return impl_->time; }
const PlantState& PlantIntegrator::state() const { return impl_->state; }
const RobotKinematics& PlantIntegrator::kinematics() {
  const PlantState& s = impl_->state;
  return impl_->rhs.kinematics_at(s.robot_q(), s.robot_qdot());
}
const PlantInputs& PlantIntegrator::inputs() const { return impl_->inputs; }
const RobotModel& PlantIntegrator::model() const { return impl_->model; }

IntegratorSnapshot PlantIntegrator::snapshot() const {
  return {impl_->time, impl_->state, impl_->inputs, impl_->next_step_hint};
}

void PlantIntegrator::restore(const IntegratorSnapshot& snapshot) {
  if (!std::isfinite(snapshot.time)) reject("snapshot.time", "finite", snapshot.time);
  check_finite_state("snapshot.state", snapshot.state);
  if (!std::isfinite(snapshot.next_step_hint) || snapshot.next_step_hint < 0.0) {
    reject("snapshot.next_step_hint", "finite and >= 0", snapshot.next_step_hint);
  }
  impl_->time = snapshot.time;
  impl_->state = snapshot.state;
  impl_->inputs = snapshot.inputs;
  // The solver restarts at every advance() from exactly these values, so nothing of the
  // interval integrated before the restore can leak into the next one.
  impl_->next_step_hint = snapshot.next_step_hint;
}

}  // namespace dualcap::plant
