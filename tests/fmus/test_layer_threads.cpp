// No global state: instances of one FMU on several threads give bit-identical results to the
// same instance run alone.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "importer.hpp"
#include "state_checks.hpp"

namespace dualcap::test {
namespace {

// Not numbered("p", i): GCC 12 warns falsely (-Wrestrict) on that operator+.
std::string numbered(const char* prefix, int i) {
  std::string name(prefix);
  name += std::to_string(i);
  return name;
}

Trajectory run(const LoadedFmu& fmu, double mass, const std::string& name) {
  Slave s(fmu, name);
  s.setup();
  s.enter_init();
  s.set("toy.mass", mass);
  s.set("toy.damping", 0.05 * mass);
  if (s.exit_init() != fmi2OK) throw std::runtime_error("init");
  const InputScript script = [mass](Slave& sl, int k) { sl.set("force", std::cos(0.01 * k * mass)); };
  return run_steps(s, script, 0, 2000, 0.001);
}

TEST(LayerThreads, TwoInstancesOnTwoThreadsEqualOneAlone) {
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  const Trajectory alone = run(fmu, 1.5, "alone");
  Trajectory a, b;
  std::thread ta([&] { a = run(fmu, 1.5, "a"); });
  std::thread tb([&] { b = run(fmu, 1.5, "b"); });
  ta.join();
  tb.join();
  EXPECT_TRUE(bit_identical(a, alone));
  EXPECT_TRUE(bit_identical(b, alone));
}

TEST(LayerThreads, ManyInstancesWithDifferentParameters) {
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  constexpr int kInstances = 6;
  std::vector<Trajectory> solo(kInstances), parallel(kInstances);
  for (int i = 0; i < kInstances; ++i) solo[i] = run(fmu, 0.5 + i, numbered("solo", i));
  std::vector<std::thread> threads;
  for (int i = 0; i < kInstances; ++i) {
    threads.emplace_back([&, i] { parallel[i] = run(fmu, 0.5 + i, numbered("p", i)); });
  }
  for (auto& t : threads) t.join();
  for (int i = 0; i < kInstances; ++i) EXPECT_TRUE(bit_identical(parallel[i], solo[i])) << i;
  EXPECT_FALSE(bit_identical(solo[0], solo[1]));  // the parameters did reach the instances
}

}  // namespace
}  // namespace dualcap::test
