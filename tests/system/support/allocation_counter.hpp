// Counts the allocations (operator new) this thread makes while a CountAllocations lives: the
// test that the per-step path allocates nothing. The replacement operators are global to the
// system_tests executable and only count while asked.
#pragma once

#include <cstddef>

namespace dualcap::master::testing {

class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  [[nodiscard]] std::size_t count() const noexcept;
};

}  // namespace dualcap::master::testing
