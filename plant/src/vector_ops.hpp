// Internal: the SUNDIALS serial vector operations the time steppers spend their time in, as
// plain loops the compiler can unroll and vectorize. SUNDIALS' own serial implementations are
// generic library code: on our 24-entry state they cost ~15 instructions per entry (callgrind),
// a quarter of a communication step. Same arithmetic in the same order: bit-identical results.
#pragma once

#include <sundials/sundials_nvector.h>

namespace dualcap::plant::detail {

// Replaces the operations in v's table (and so in every clone made from it afterwards); v must
// be a serial vector (N_VNew_Serial).
void install_fast_serial_ops(N_Vector v);

// w = 1 / (rtol |y| + atol), the error weights of scalar tolerances, in one pass: what CVODE and
// ARKODE compute at every restart with four vector operations (|y|, scaled, shifted, inverted)
// and a check of the smallest denominator. -1 for tolerances that could make a denominator
// <= 0, rtol < 0 or atol <= 0 (IntegratorSettings rejects them earlier); w is then unchanged.
int scalar_tolerance_weights(N_Vector y, realtype rtol, realtype atol, N_Vector w);

}  // namespace dualcap::plant::detail
