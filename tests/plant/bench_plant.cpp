// Measurements behind the choice of the default integrator (docs/INTEGRATOR.md):
//  - BM_Rhs: one evaluation of the right-hand side (kinematics, H, c, LDLT solve);
//  - BM_Advance: one 1 ms advance() with constant torques, along a trajectory;
//  - BM_Accuracy: 1 s of 1 ms steps, with the error against a very tight reference as counters.
// Arguments: method (0 Adams, 1 BDF, 2 ERK), order (0 = default), -log10(relative tolerance).
#include <benchmark/benchmark.h>

#include <cmath>

#include "dualcap/plant/integrator.hpp"
#include "integrator_fixtures.hpp"

namespace dualcap::plant {
namespace {

using testing::kStep;

IntegratorSettings settings_from(const benchmark::State& state) {
  IntegratorSettings s;
  s.method = static_cast<IntegratorMethod>(state.range(0));
  s.order = static_cast<int>(state.range(1));
  s.relative_tolerance = std::pow(10.0, -static_cast<double>(state.range(2)));
  s.absolute_tolerance = 1e-2 * s.relative_tolerance;  // default ratio (1e-8 / 1e-10)
  return s;
}

void BM_Rhs(benchmark::State& state) {
  const PlantParameters p = PlantParameters::paper();
  const RobotModel model(p);
  const PlantState s = testing::moving_start(p);
  PlantInputs in;
  in.joint_torque = testing::schedule_torque(0.3);
  RobotKinematics scratch;
  PlantVector qddot;
  for (auto _ : state) {
    plant_derivative(model, in, s, scratch, qddot);
    benchmark::DoNotOptimize(qddot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Rhs);

void BM_Advance(benchmark::State& state) {
  const PlantParameters p = PlantParameters::paper();
  PlantIntegrator integrator(p, settings_from(state));
  integrator.reset(0.0, testing::moving_start(p));
  PlantInputs in;
  in.joint_torque = testing::schedule_torque(0.0);
  integrator.set_inputs(in);
  const IntegratorSnapshot start = integrator.snapshot();
  long evaluations = 0;
  long steps = 0;
  for (auto _ : state) {
    if (integrator.time() >= 1.0 - 0.5 * kStep) integrator.restore(start);  // stay on 1 s
    const AdvanceResult r = integrator.advance(integrator.time() + kStep);
    if (!r.ok) state.SkipWithError(r.message.c_str());
    evaluations += r.rhs_evaluations;
    ++steps;
  }
  state.counters["rhs/step"] = static_cast<double>(evaluations) / static_cast<double>(steps);
}

// Reference: ERK order 8 at 1e-14, checked in docs/INTEGRATOR.md against CVODE Adams at 1e-13.
PlantState reference_after_one_second() {
  const PlantParameters p = PlantParameters::paper();
  IntegratorSettings s;
  s.method = IntegratorMethod::arkode_erk;
  s.order = 8;
  s.relative_tolerance = 1e-14;
  s.absolute_tolerance = 1e-16;
  PlantIntegrator integrator(p, s);
  integrator.reset(0.0, testing::moving_start(p));
  testing::run_steps(integrator, 1000, true);
  return integrator.state();
}

void BM_Accuracy(benchmark::State& state) {
  static const PlantState reference = reference_after_one_second();
  const PlantParameters p = PlantParameters::paper();
  const IntegratorSettings settings = settings_from(state);
  double q_error = 0.0;
  double qdot_error = 0.0;
  long evaluations = 0;
  for (auto _ : state) {
    PlantIntegrator integrator(p, settings);
    integrator.reset(0.0, testing::moving_start(p));
    evaluations = 0;
    for (int n = 0; n < 1000; ++n) {
      PlantInputs in;
      in.joint_torque = testing::schedule_torque(integrator.time());
      integrator.set_inputs(in);
      const AdvanceResult r = integrator.advance(integrator.time() + kStep);
      if (!r.ok) state.SkipWithError(r.message.c_str());
      evaluations += r.rhs_evaluations;
    }
    q_error = (integrator.state().q - reference.q).lpNorm<Eigen::Infinity>();
    qdot_error = (integrator.state().qdot - reference.qdot).lpNorm<Eigen::Infinity>();
  }
  state.counters["err_q"] = q_error;
  state.counters["err_qdot"] = qdot_error;
  state.counters["rhs/step"] = static_cast<double>(evaluations) / 1000.0;
}

void method_grid(benchmark::internal::Benchmark* b) {
  b->ArgNames({"method", "order", "tol"});
  for (int tol : {6, 8, 10}) {
    b->Args({0, 0, tol});
    b->Args({1, 0, tol});
    for (int order : {0, 4, 5, 6, 8}) b->Args({2, order, tol});
  }
}

BENCHMARK(BM_Advance)->Apply(method_grid)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Accuracy)->Apply(method_grid)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dualcap::plant

BENCHMARK_MAIN();
