// Numerical faults inside fmi2DoStep: an integrator that fails (a budget of one
// internal step, NaN or huge inputs) ends the step with fmi2Discard or fmi2Error, says why
// through the logger, and fmi2GetRealStatus(fmi2LastSuccessfulTime) gives the last time that
// was reached; the instance stays usable for reset and free.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "importer.hpp"

namespace dualcap::robustness {
namespace {

using test::LoadedFmu;
using test::LogCapture;
using test::Slave;

constexpr double kStep = 1e-3;

struct Fault {
  std::string what;
  fmi2Status status;  // of the failing step
  double failed_at;   // communication point of the failing step
  double last_successful;
};

// Runs steps of kStep from `t` until one does not return fmi2OK (at most `steps`).
Fault step_until_failure(Slave& s, int steps, double t = 0.0) {
  for (int k = 0; k < steps; ++k) {
    const fmi2Status status = s.step(t, kStep);
    if (status != fmi2OK) {
      fmi2Real last = std::numeric_limits<double>::quiet_NaN();
      const fmi2Status asked = s.lib().GetRealStatus(s.component(), fmi2LastSuccessfulTime, &last);
      // After fmi2Discard (stepFailed) the status can be asked; after fmi2Error the standard
      // allows no status call, and the FMU must refuse it rather than answer.
      EXPECT_EQ(asked, status == fmi2Discard ? fmi2OK : fmi2Error) << "fmi2GetRealStatus after " << status;
      return {"", status, t, last};
    }
    t += kStep;
  }
  return {"", fmi2OK, t, t};
}

bool logged_with_status(const LogCapture& log, fmi2Status status) {
  for (const auto& r : log.records()) {
    if (r.status == status && !r.message.empty()) return true;
  }
  return false;
}

TEST(NumericalFaults, PlantWithAOneStepBudgetDiscardsAndNamesTheLastGoodTime) {
  const LoadedFmu fmu(DUALCAP_PLANT_FMU);
  LogCapture log;
  Slave s(fmu, "plant", &log, /*logging_on=*/true);
  ASSERT_EQ(s.set_int("solver.max_steps", 1), fmi2OK);
  s.initialize();
  // Inputs that need many internal steps per communication step: a stiff push at both tips.
  ASSERT_EQ(s.set("tip1.fx", -50.0), fmi2OK);
  ASSERT_EQ(s.set("arm1.tau[1]", 5.0), fmi2OK);
  const Fault f = step_until_failure(s, 200);
  ASSERT_NE(f.status, fmi2OK) << "the integrator never ran out of its one-step budget";
  EXPECT_TRUE(f.status == fmi2Discard || f.status == fmi2Error) << f.status;
  // The last good time lies in the failing step, not before the run and not past its end.
  EXPECT_GE(f.last_successful, f.failed_at - 1e-15);
  EXPECT_LT(f.last_successful, f.failed_at + kStep);
  EXPECT_TRUE(logged_with_status(log, f.status)) << "no message with the step's status";
  // The instance is not lost: it resets and runs again with a sane budget.
  ASSERT_EQ(s.lib().Reset(s.component()), fmi2OK);
  ASSERT_EQ(s.set_int("solver.max_steps", 5000), fmi2OK);
  s.initialize();
  EXPECT_EQ(s.step(0.0, kStep), fmi2OK);
}

class NonFiniteInput : public ::testing::TestWithParam<double> {};

TEST_P(NonFiniteInput, PlantRefusesTheStepWithAMessage) {
  const LoadedFmu fmu(DUALCAP_PLANT_FMU);
  LogCapture log;
  Slave s(fmu, "plant", &log, /*logging_on=*/true);
  s.initialize();
  ASSERT_EQ(s.step(0.0, kStep), fmi2OK);
  ASSERT_EQ(s.set("arm2.tau[1]", GetParam()), fmi2OK);
  const Fault f = step_until_failure(s, 50, kStep);
  ASSERT_NE(f.status, fmi2OK) << "a torque of " << GetParam() << " went unnoticed for 50 steps";
  EXPECT_TRUE(f.status == fmi2Discard || f.status == fmi2Error) << f.status;
  if (f.status == fmi2Discard) {
    EXPECT_GE(f.last_successful, kStep - 1e-15);  // the first step was good
    EXPECT_LE(f.last_successful, f.failed_at + kStep);
  }
  EXPECT_TRUE(logged_with_status(log, f.status));
  for (const auto& r : log.records()) std::printf("[ fault log ] %s\n", r.message.c_str());
  // Not lost: the instance resets and runs again.
  ASSERT_EQ(s.lib().Reset(s.component()), fmi2OK);
  s.initialize();
  EXPECT_EQ(s.step(0.0, kStep), fmi2OK);
}

INSTANTIATE_TEST_SUITE_P(Torques, NonFiniteInput,
                         ::testing::Values(std::numeric_limits<double>::quiet_NaN(),
                                           std::numeric_limits<double>::infinity(), 1e300));

}  // namespace
}  // namespace dualcap::robustness
