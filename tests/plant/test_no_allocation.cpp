// The per-step path allocates nothing: this executable interposes the C allocator (which
// operator new and SUNDIALS both end in) and counts calls while advance() runs.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>

#include "integrator_fixtures.hpp"

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

namespace {
// Test-harness state: one counter for the whole process, switched on around the measured code.
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
void count() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  count();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  count();
  *out = __libc_memalign(alignment, size);
  return *out != nullptr ? 0 : ENOMEM;
}
}

namespace dualcap::plant {
namespace {

class NoAllocation : public ::testing::TestWithParam<IntegratorMethod> {};

TEST_P(NoAllocation, AdvanceAndRhsAllocateNothing) {
  const PlantParameters p = PlantParameters::paper();
  IntegratorSettings settings;
  settings.method = GetParam();
  PlantIntegrator it(p, settings);
  it.reset(0.0, testing::moving_start(p));
  ASSERT_TRUE(testing::run_steps(it, 5, true));  // warm up: first-call setup may allocate

  // The counter works: an allocation made here is seen.
  counting = true;
  void* probe = std::malloc(64);
  counting = false;
  std::free(probe);
  ASSERT_EQ(allocations.exchange(0), 1);

  PlantInputs in;
  RobotKinematics scratch;
  PlantVector qddot;
  counting = true;
  bool ok = true;
  for (int n = 0; n < 200; ++n) {
    in.joint_torque = testing::schedule_torque(it.time());
    in.tip_wrench[n % 2].force = {0.1 * n, -0.05 * n};
    it.set_inputs(in);
    ok = ok && it.advance(it.time() + testing::kStep).ok;
    const IntegratorSnapshot snap = it.snapshot();
    it.restore(snap);
    plant_derivative(it.model(), in, it.state(), scratch, qddot);
  }
  counting = false;
  EXPECT_TRUE(ok);
  EXPECT_EQ(allocations.exchange(0), 0);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, NoAllocation,
                         ::testing::Values(IntegratorMethod::cvode_adams,
                                           IntegratorMethod::cvode_bdf,
                                           IntegratorMethod::arkode_erk));

}  // namespace
}  // namespace dualcap::plant
