// Internal: three of the SUNDIALS serial vector operations the time stepper spends its time in,
// as plain loops the compiler can unroll and vectorize; every other operation is SUNDIALS' own.
//
// Kept because each saves more than 5 % of a communication step. Measured with callgrind on
// `dualcap bench --sim-time 6 --repeat 1` (Case 3, 6000 steps of 1 ms through the FMUs, the
// grasp from 3.35 s), instructions per communication step spent in the operation with these
// loops and with SUNDIALS' serial ones (Debian 12's libsundials 6.4) in their place:
//   N_VLinearCombination (the Runge-Kutta stages)  2.0 k against 13.0 k (SUNDIALS' fallback of
//     N_VScale and N_VLinearSum; its fused N_VLinearCombination_Serial costs 14.0 k): 30 %
//   N_VScale                                       0.7 k against  4.1 k:  9 %
//   N_VWrmsNorm (the step controller's error norm) 0.4 k against  2.9 k:  7 %
// of a step of 37.1 k instructions with them (54 k without: the three together save 31 %).
// SUNDIALS' own serial loops are generic library code: about 15 instructions per entry on our
// 24-entry state, against about 3 for these. The other operations, and the error weights
// (ERKStepSStolerances, CVodeSStolerances), are SUNDIALS' own: loops of the same kind for
// N_VLinearSum and the weights' N_VAbs, N_VAddConst, N_VInv saved 0.5 k (1.4 %) and 1.3 k
// (3.7 %) of a step.
#pragma once

#include <sundials/sundials_nvector.h>

namespace dualcap::plant::detail {

// Replaces those three operations in v's table (and so in every clone made from it afterwards);
// v must be a serial vector (N_VNew_Serial).
void install_fast_serial_ops(N_Vector v);

}  // namespace dualcap::plant::detail
