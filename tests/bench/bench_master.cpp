// Master overhead per FMU call on trivial FMUs (tests/master/test_fmus): what Instance adds to
// an fmi2 call (status check, span handling) plus the call through the function table. The
// models do next to nothing, so the time is the master's and the FMI ABI's.
//  - BM_DoStep: fmi2DoStep of the Dahlquist FMU (one explicit update inside);
//  - BM_GetReal / BM_SetReal: one Real by value reference (feedthrough FMU);
//  - BM_SetStepGet: a communication step of a feedthrough unit: set input, doStep, get output.
#include <benchmark/benchmark.h>

#include <array>
#include <memory>
#include <optional>

#include "dualcap/master/fmi/fmu.hpp"
#include "dualcap/master/fmi/instance.hpp"

namespace dualcap::master {
namespace {

constexpr double kStep = 1e-3;

// An instance through initialization, ready to step from t = 0.
Instance ready_instance(const char* file) {
  Instance instance(Fmu::load(std::string(DUALCAP_TEST_FMU_DIR) + "/" + file), "bench");
  instance.setup_experiment(0.0, std::nullopt, std::nullopt);
  instance.enter_initialization_mode();
  instance.exit_initialization_mode();
  return instance;
}

void BM_DoStep(benchmark::State& state) {
  Instance instance = ready_instance("dahlquist.fmu");
  double t = 0.0;
  for (auto _ : state) {
    instance.do_step(t, kStep);
    t += kStep;
  }
}
BENCHMARK(BM_DoStep);

void BM_GetReal(benchmark::State& state) {
  Instance instance = ready_instance("feedthrough.fmu");
  const std::array<Instance::ValueReference, 1> vr{1};  // real_out
  std::array<fmi2::fmi2Real, 1> value{};
  for (auto _ : state) {
    instance.get_real(vr, value);
    benchmark::DoNotOptimize(value.data());
  }
}
BENCHMARK(BM_GetReal);

void BM_SetReal(benchmark::State& state) {
  Instance instance = ready_instance("feedthrough.fmu");
  const std::array<Instance::ValueReference, 1> vr{0};  // real_in
  std::array<fmi2::fmi2Real, 1> value{0.5};
  for (auto _ : state) {
    value[0] += 1e-9;
    instance.set_real(vr, value);
  }
}
BENCHMARK(BM_SetReal);

void BM_SetStepGet(benchmark::State& state) {
  Instance instance = ready_instance("feedthrough.fmu");
  const std::array<Instance::ValueReference, 1> in{0};
  const std::array<Instance::ValueReference, 1> out{1};
  std::array<fmi2::fmi2Real, 1> u{0.5};
  std::array<fmi2::fmi2Real, 1> y{};
  double t = 0.0;
  for (auto _ : state) {
    instance.set_real(in, u);
    instance.do_step(t, kStep);
    instance.get_real(out, y);
    benchmark::DoNotOptimize(y.data());
    t += kStep;
  }
}
BENCHMARK(BM_SetStepGet);

}  // namespace
}  // namespace dualcap::master

BENCHMARK_MAIN();
