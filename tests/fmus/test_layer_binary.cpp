// The toy binary, as packed: exports and run-time dependencies.
#include <gtest/gtest.h>

#include "binary_checks.hpp"

namespace dualcap::test {
namespace {

TEST(LayerBinary, ExportsOnlyFmi2Functions) {
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  expect_only_fmi2_exports(fmu.binary());
}

TEST(LayerBinary, NeedsOnlySystemLibraries) {
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  expect_only_system_libraries(fmu.binary());
}

}  // namespace
}  // namespace dualcap::test
