// Test-binary instrumentation: replaces the global operator new/delete with versions that count
// every allocation, so a test can assert that a per-step path allocates nothing.
// Include in exactly ONE source file of a test executable (replacement functions cannot be
// inline); read dualcap::testing::operator_new_calls around the code under test.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace dualcap::testing {
inline std::atomic<long> operator_new_calls{0};
}  // namespace dualcap::testing

void* operator new(std::size_t size) {
  dualcap::testing::operator_new_calls.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
