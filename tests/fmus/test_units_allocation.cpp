// The per-step path (fmi2SetReal/Boolean, fmi2DoStep, fmi2GetReal/Integer/Boolean) allocates
// nothing, in every unit. This executable interposes malloc and friends (exported with
// ENABLE_EXPORTS, so the dlopen()ed FMU binaries bind to them) and counts the calls made while
// a counting window is open.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>

#include "state_checks.hpp"
#include "units.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  count();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  count();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  count();
  *out = __libc_memalign(alignment, n);
  return *out != nullptr ? 0 : 12;  // ENOMEM
}
}

namespace dualcap::test {
namespace {

class UnitAllocation : public ::testing::TestWithParam<UnitCase> {};

TEST_P(UnitAllocation, StepsAllocateNothing) {
  const LoadedFmu fmu(GetParam().fmu);
  Slave s(fmu, "u");
  s.initialize();
  const auto& md = fmu.md();
  // Value references and buffers prepared outside the window, as an importer does.
  std::vector<fmi2ValueReference> real_in, real_out, int_out, bool_out, bool_in;
  for (const auto& v : md.variables) {
    if (v.causality == "input" && v.type == "Real") real_in.push_back(v.vr);
    if (v.causality == "input" && v.type == "Boolean") bool_in.push_back(v.vr);
    if (v.causality == "output" && v.type == "Real") real_out.push_back(v.vr);
    if (v.causality == "output" && v.type == "Integer") int_out.push_back(v.vr);
    if (v.causality == "output" && v.type == "Boolean") bool_out.push_back(v.vr);
  }
  std::vector<fmi2Real> rin(real_in.size()), rout(real_out.size());
  std::vector<fmi2Integer> iout(int_out.size() + 1);
  std::vector<fmi2Boolean> bin(bool_in.size() + 1), bout(bool_out.size() + 1);
  // Warm up with the unit's own script: inputs as in a lively run.
  run_steps(s, GetParam().script, 0, 50, 1e-3);
  ASSERT_EQ(fmu.lib().GetReal(s.component(), real_in.data(), real_in.size(), rin.data()), fmi2OK);
  const Fmi2Library& f = fmu.lib();
  int failures = 0;
  g_allocations = 0;
  g_counting = true;
  for (int k = 50; k < 150; ++k) {
    rin[k % rin.size()] += 1e-5;
    if (!bin.empty()) bin[0] = k % 20 < 10 ? fmi2True : fmi2False;
    failures += f.SetReal(s.component(), real_in.data(), real_in.size(), rin.data()) != fmi2OK;
    failures += f.SetBoolean(s.component(), bool_in.data(), bool_in.size(), bin.data()) != fmi2OK;
    failures += f.DoStep(s.component(), k * 1e-3, 1e-3, fmi2True) != fmi2OK;
    failures += f.GetReal(s.component(), real_out.data(), real_out.size(), rout.data()) != fmi2OK;
    failures += f.GetInteger(s.component(), int_out.data(), int_out.size(), iout.data()) != fmi2OK;
    failures += f.GetBoolean(s.component(), bool_out.data(), bool_out.size(), bout.data()) != fmi2OK;
  }
  g_counting = false;
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(g_allocations.load(), 0) << GetParam().name << ": allocations in 100 steps";
}

TEST(UnitAllocationProbe, TheCounterSeesAllocationsInTheFmu) {
  // Instantiation allocates: if this counts nothing, the interposition does not work and the
  // test above proves nothing.
  const LoadedFmu fmu(DUALCAP_CONTACT_FMU);
  const fmi2CallbackFunctions cb{&LogCapture::logger, nullptr, nullptr, nullptr, nullptr};
  const char* guid = fmu.md().guid.c_str();
  g_allocations = 0;
  g_counting = true;
  fmi2Component c = fmu.lib().Instantiate("probe", fmi2CoSimulation, guid, "", &cb, fmi2False, fmi2False);
  g_counting = false;
  ASSERT_NE(c, nullptr);
  fmu.lib().FreeInstance(c);
  EXPECT_GT(g_allocations.load(), 0);
}

INSTANTIATE_TEST_SUITE_P(Units, UnitAllocation, ::testing::ValuesIn(unit_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace dualcap::test
