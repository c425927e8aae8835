// Many instances of the units in one process, on several threads: bit-identical to one alone.
#include <gtest/gtest.h>

#include <thread>

#include "units.hpp"

namespace dualcap::test {
namespace {

Trajectory run_alone(const LoadedFmu& fmu, const InputScript& script, const std::string& name) {
  Slave s(fmu, name);
  s.initialize();
  return run_steps(s, script, 0, 200, 1e-3);
}

class UnitThreads : public ::testing::TestWithParam<UnitCase> {};

TEST_P(UnitThreads, TwoInstancesOnTwoThreadsEqualOneAlone) {
  const LoadedFmu fmu(GetParam().fmu);
  const Trajectory alone = run_alone(fmu, GetParam().script, "alone");
  Trajectory a, b;
  std::thread ta([&] { a = run_alone(fmu, GetParam().script, "a"); });
  std::thread tb([&] { b = run_alone(fmu, GetParam().script, "b"); });
  ta.join();
  tb.join();
  EXPECT_TRUE(bit_identical(a, alone));
  EXPECT_TRUE(bit_identical(b, alone));
}

TEST(UnitThreadsMixed, AllThreeUnitsAtOnce) {
  std::vector<std::unique_ptr<LoadedFmu>> fmus;
  std::vector<Trajectory> alone, together(unit_cases().size());
  for (const auto& c : unit_cases()) {
    fmus.push_back(std::make_unique<LoadedFmu>(c.fmu));
    alone.push_back(run_alone(*fmus.back(), c.script, c.name));
  }
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < unit_cases().size(); ++i) {
    threads.emplace_back([&, i] { together[i] = run_alone(*fmus[i], unit_cases()[i].script, "t"); });
  }
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < alone.size(); ++i) EXPECT_TRUE(bit_identical(together[i], alone[i])) << i;
}

INSTANTIATE_TEST_SUITE_P(Units, UnitThreads, ::testing::ValuesIn(unit_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace dualcap::test
