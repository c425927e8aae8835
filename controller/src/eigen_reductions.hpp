// Fixed-length sums and products in the order Eigen 3.4 evaluates them, for the controller's
// fixed-size factorizations (fixed_lu.hpp, fixed_ldlt.hpp): each one gives Eigen's bits only if
// every reduction is taken in Eigen's order, which depends on how the operands lie in memory.
#pragma once

namespace dualcap::controller::detail {

// Sum (or product) of term(i) for i in [start, start + length), split in halves as Eigen's
// unrolled reductions of a strided vector do: ((t0) + (t1 + t2)) + ((t3) + (t4 + t5)) for six
// terms.
template <int start, int length, class Term, class Op>
double halving_reduce(const Term& term, const Op& op) {
  static_assert(length > 0);
  if constexpr (length == 1) {
    return term(start);
  } else {
    constexpr int half = length / 2;
    return op(halving_reduce<start, half>(term, op),
              halving_reduce<start + half, length - half>(term, op));
  }
}

template <int start, int length, class Term>
double halving_sum(const Term& term) {
  return halving_reduce<start, length>(term, [](double x, double y) { return x + y; });
}

// Sum of term(i) for i in [start, start + length) in the order Eigen 3.4 reduces a contiguous
// fixed-size vector with two-lane packets (SSE2 on x86-64, NEON on AArch64): the pairs
// (t0, t1), (t2, t3), ... added lane by lane in halving order, then the two lanes, then an odd
// last term: ((t0 + t2) + (t1 + t3)) + t4 for five terms.
template <int start, int length, class Term>
double pairwise_lane_sum(const Term& term) {
  static_assert(length > 0);
  constexpr int pairs = length / 2;
  if constexpr (pairs == 0) {
    return term(start);
  } else {
    const auto lane = [&term](int offset) {
      return halving_sum<0, pairs>([&term, offset](int m) { return term(start + 2 * m + offset); });
    };
    const double sum = lane(0) + lane(1);
    if constexpr (length % 2 == 1) {
      return sum + term(start + length - 1);
    } else {
      return sum;
    }
  }
}

}  // namespace dualcap::controller::detail
