#include "vector_ops.hpp"

#include <cmath>

#include <nvector/nvector_serial.h>

namespace dualcap::plant::detail {
namespace {

// The plant's state vector, y = [q; qdot] of 12 coordinates: the loops below are instantiated
// for this length too, fully unrolled and vectorized without the run-time trip count and alias
// checks (the same arithmetic per entry).
constexpr sunindextype kPlantStateLength = 24;

// SUNDIALS lets the result be one of the operands. The element-wise loops read entry j of
// every operand before writing entry j of the result; linear_combination checks explicitly.

// z = c x
template <sunindextype length>  // 0: n given at run time
void scale_n(realtype c, const realtype* xd, realtype* zd, sunindextype n = length) {
  if constexpr (length > 0) n = length;
  for (sunindextype j = 0; j < n; ++j) zd[j] = c * xd[j];
}
void scale(realtype c, N_Vector x, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(z);
  if (n == kPlantStateLength) {
    scale_n<kPlantStateLength>(c, NV_DATA_S(x), NV_DATA_S(z));
  } else {
    scale_n<0>(c, NV_DATA_S(x), NV_DATA_S(z), n);
  }
}

// z = sum_i c_i X_i operand by operand, z not among X_1 ... X_{nvec-1}; `length` fixed, or
// 0 for n given at run time.
template <sunindextype length>
void combine_operands(int nvec, const realtype* c, N_Vector* x, realtype* zd,
                      sunindextype n = length) {
  if constexpr (length > 0) n = length;
  const realtype* x0 = NV_DATA_S(x[0]);
  for (sunindextype j = 0; j < n; ++j) zd[j] = c[0] * x0[j];
  for (int i = 1; i < nvec; ++i) {
    const realtype ci = c[i];
    const realtype* xi = NV_DATA_S(x[i]);
    for (sunindextype j = 0; j < n; ++j) zd[j] += ci * xi[j];
  }
}

// z = sum_i c_i X_i (the Runge-Kutta stage combinations), summed in the order of i: what
// N_VLinearCombination computes for a serial vector without fused operations (the default),
// c_0 X_0 and then z += c_i X_i, never factored.
int linear_combination(int nvec, realtype* c, N_Vector* x, N_Vector z) {
  if (nvec < 1) return -1;
  const sunindextype n = NV_LENGTH_S(z);
  realtype* zd = NV_DATA_S(z);
  bool later_operand_is_result = false;
  for (int i = 1; i < nvec; ++i) later_operand_is_result = later_operand_is_result || x[i] == z;
  if (later_operand_is_result) {  // entry by entry: every operand read before z is written
    for (sunindextype j = 0; j < n; ++j) {
      realtype sum = c[0] * NV_DATA_S(x[0])[j];
      for (int i = 1; i < nvec; ++i) sum += c[i] * NV_DATA_S(x[i])[j];
      zd[j] = sum;
    }
    return 0;
  }
  // Operand by operand (contiguous, vectorizable): the same sums in the same order per entry.
  if (n == kPlantStateLength) {
    combine_operands<kPlantStateLength>(nvec, c, x, zd);
  } else {
    combine_operands<0>(nvec, c, x, zd, n);
  }
  return 0;
}

// sqrt(sum (x_j w_j)^2 / n), the error norm of the step controllers.
realtype wrms_norm(N_Vector x, N_Vector w) {
  const sunindextype n = NV_LENGTH_S(x);
  const realtype* xd = NV_DATA_S(x);
  const realtype* wd = NV_DATA_S(w);
  realtype sum = 0.0;
  for (sunindextype j = 0; j < n; ++j) {
    const realtype p = xd[j] * wd[j];
    sum += p * p;
  }
  return std::sqrt(sum / static_cast<realtype>(n));
}

}  // namespace

void install_fast_serial_ops(N_Vector v) {
  v->ops->nvscale = &scale;
  v->ops->nvlinearcombination = &linear_combination;
  v->ops->nvwrmsnorm = &wrms_norm;
}

}  // namespace dualcap::plant::detail
