// The self-check of an allocation counter: one heap allocation that no compiler may leave out.
// A new-expression may be elided ([expr.new]), and clang does elide a make_unique whose result
// is unused; a direct call of the allocation function is an ordinary call and must happen.
#pragma once

#include <new>

namespace dualcap::testing {

inline void allocate_once() { ::operator delete(::operator new(sizeof(double))); }

}  // namespace dualcap::testing
