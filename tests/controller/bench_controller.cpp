// Cost of one CaptureController::step (model evaluation, generalized Jacobian, path law, RMRC).
#include <benchmark/benchmark.h>

#include <numbers>

#include "dualcap/controller/capture_controller.hpp"

namespace {

using namespace dualcap;

controller::ControllerInputs paper_inputs() {
  constexpr double deg = std::numbers::pi / 180.0;
  controller::ControllerInputs in;
  in.q.segment<3>(plant::index::arm1) << 78.0 * deg, -90.0 * deg, -78.0 * deg;
  in.q.segment<3>(plant::index::arm2) << -78.0 * deg, 90.0 * deg, 78.0 * deg;
  in.qdot << 0.01, -0.02, 0.03, 0.2, -0.1, 0.05, -0.3, 0.15, 0.1;
  in.target.position = {0.02, 0.33};
  in.target.velocity = {0.03, 0.06};
  return in;
}

void run(benchmark::State& state, controller::Phase phase) {
  controller::CaptureController c(plant::PlantParameters::paper(),
                                  controller::ControllerParameters{});
  controller::SequenceState s;
  s.phase = phase;
  s.tracking_arm = phase == controller::Phase::tracking ? 1 : -1;
  s.last_contact_arm = 0;
  const controller::ControllerInputs in = paper_inputs();
  for (auto _ : state) {
    c.set_sequence_state(s);
    benchmark::DoNotOptimize(c.step(in).joint_torque.data());
  }
}

void BM_StepApproach(benchmark::State& state) { run(state, controller::Phase::approach); }
void BM_StepTracking(benchmark::State& state) { run(state, controller::Phase::tracking); }
BENCHMARK(BM_StepApproach);
BENCHMARK(BM_StepTracking);

}  // namespace

BENCHMARK_MAIN();
