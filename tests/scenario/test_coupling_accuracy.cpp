// The monolithic reference's integrator settings, shared by `dualcap accuracy` and `dualcap bench`.
#include <gtest/gtest.h>

#include "dualcap/scenario/coupling_accuracy.hpp"

namespace dualcap::scenario {
namespace {

TEST(ReferenceIntegrator, TightensTheToleranceAndTakesTheOrderFourTableForErk) {
  plant::IntegratorSettings base;
  base.max_internal_steps = 12345;
  const plant::IntegratorSettings r = reference_integrator(base, 1e-11);
  EXPECT_EQ(r.method, plant::IntegratorMethod::arkode_erk);
  EXPECT_EQ(r.relative_tolerance, 1e-11);
  EXPECT_DOUBLE_EQ(r.absolute_tolerance, 1e-13);
  EXPECT_EQ(r.order, 4);
  EXPECT_EQ(r.max_internal_steps, 12345);  // the rest is the caller's
}

TEST(ReferenceIntegrator, LeavesACvodeMethodsOrderAsGiven) {
  plant::IntegratorSettings base;
  base.method = plant::IntegratorMethod::cvode_adams;
  base.order = 7;
  const plant::IntegratorSettings r = reference_integrator(base, 1e-10);
  EXPECT_EQ(r.order, 7);
  EXPECT_EQ(r.relative_tolerance, 1e-10);
}

}  // namespace
}  // namespace dualcap::scenario
