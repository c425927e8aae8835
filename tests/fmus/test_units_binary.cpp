// The three packaged binaries: exports and run-time dependencies.
#include <gtest/gtest.h>

#include "binary_checks.hpp"
#include "units.hpp"

namespace dualcap::test {
namespace {

class UnitBinary : public ::testing::TestWithParam<UnitCase> {};

TEST_P(UnitBinary, ExportsOnlyFmi2Functions) {
  const LoadedFmu fmu(GetParam().fmu);
  expect_only_fmi2_exports(fmu.binary());
}

TEST_P(UnitBinary, NeedsOnlySystemLibraries) {
  const LoadedFmu fmu(GetParam().fmu);
  expect_only_system_libraries(fmu.binary());
  std::cout << "[ ldd      ] " << GetParam().name << ":";
  for (const auto& lib : needed_libraries(fmu.binary())) std::cout << ' ' << lib;
  std::cout << '\n';
}

INSTANTIATE_TEST_SUITE_P(Units, UnitBinary, ::testing::ValuesIn(unit_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace dualcap::test
