// Bit-for-bit equality of two Eigen objects of doubles: what == cannot tell (-0.0 against 0.0,
// NaN), for the tests that pin a rewrite to the arithmetic it replaced.
#pragma once

#include <cstddef>
#include <cstring>

namespace dualcap::testing {

template <class A, class B>
bool same_bits(const A& a, const B& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

}  // namespace dualcap::testing
