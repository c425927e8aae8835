// LDL^T factorization with symmetric diagonal pivoting of a fixed-size symmetric matrix,
// P A P^T = L D L^T, and its solve: the damped least-squares solve of the controller.
//
// Why not Eigen::LDLT: for a fixed 6x6 it factors through blocks of run-time size and first
// computes the matrix's L1 norm, which only its rcond() reads; that was 1.15 k instructions per
// controller step in the grasp, where the damping is on. Here every loop length is known at
// compile time and nothing is computed that the solve does not use.
//
// The arithmetic is Eigen 3.4's LDLT<Lower>, operation for operation, so that the results are the
// same bits and moving to this class changed no trajectory (tests/controller/test_fixed_ldlt.cpp
// compares factors, pivots and solutions with Eigen's bit for bit):
//   - step k takes the first diagonal entry of largest magnitude in the trailing corner as the
//     pivot and exchanges it into place touching only the lower triangle;
//   - with t_j = d_j l_kj, the pivot becomes a_kk - sum_j l_kj t_j and the column below it
//     a_ik - sum_j l_ij t_j, both sums in the order of j, then the column is divided by the pivot;
//   - a zero (or not-a-number) pivot at step 0 means a zero diagonal: Eigen then stops, with no
//     exchanges, and so does this;
//   - the solve permutes, runs L forwards (sums split in halves, as Eigen's unrolled reductions
//     of a strided row do), divides by D where |d_i| > DBL_MIN and zeroes the entry elsewhere
//     (the pseudo-inverse of D), runs L^T backwards (sums over a contiguous column, which Eigen
//     reduces two lanes at a time), and permutes back.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Core>

#include "eigen_reductions.hpp"

namespace dualcap::controller::detail {

template <int n>
class FixedLdlt {
 public:
  using Matrix = Eigen::Matrix<double, n, n>;
  using Vector = Eigen::Matrix<double, n, 1>;

  // The order above holds where Eigen's packets of doubles are two wide; elsewhere (an AVX
  // build) the controller uses Eigen::LDLT itself.
  static constexpr bool matches_eigen = Eigen::internal::packet_traits<double>::size == 2;

  explicit FixedLdlt(const Matrix& a) : ldl_(a) { factor<0>(); }

  // x with A x = b, through the pseudo-inverse of D: finite where A is singular.
  Vector solve(const Vector& b) const {
    Vector x = b;
    for (int k = 0; k < n; ++k) std::swap(x[k], x[swap_[k]]);
    forward<1>(x);
    for (int i = 0; i < n; ++i) {
      const double d = ldl_(i, i);
      x[i] = std::abs(d) > std::numeric_limits<double>::min() ? x[i] / d : 0.0;
    }
    backward<1>(x);
    for (int k = n - 1; k >= 0; --k) std::swap(x[k], x[swap_[k]]);
    return x;
  }

  // L strictly below the diagonal (unit diagonal implied), D on it, A's upper triangle above.
  const Matrix& factors() const { return ldl_; }
  int pivot(int k) const { return swap_[k]; }  // row and column k were exchanged with this one

 private:
  template <int k>
  void factor() {
    if constexpr (k < n) {
      int biggest = k;
      double size = std::abs(ldl_(k, k));
      for (int i = k + 1; i < n; ++i) {
        if (std::abs(ldl_(i, i)) > size) {
          size = std::abs(ldl_(i, i));
          biggest = i;
        }
      }
      swap_[k] = biggest;
      if (biggest != k) exchange(k, biggest);

      if constexpr (k > 0) {
        std::array<double, k> t;  // every entry written on the next line
        for (int j = 0; j < k; ++j) t[j] = ldl_(j, j) * ldl_(k, j);
        ldl_(k, k) -= ordered_dot<k>(k, t);
        for (int i = k + 1; i < n; ++i) ldl_(i, k) -= ordered_dot<k>(i, t);
      }

      const double pivot = ldl_(k, k);
      const bool valid = std::abs(pivot) > 0.0;
      if (k == 0 && !valid) {  // a zero diagonal: nothing to factor
        for (int j = 0; j < n; ++j) swap_[j] = j;
        return;
      }
      if (valid) {
        for (int i = k + 1; i < n; ++i) ldl_(i, k) /= pivot;
      }
      factor<k + 1>();
    }
  }

  // Symmetric exchange of k and p > k in the lower triangle, as Eigen does it.
  void exchange(int k, int p) {
    for (int j = 0; j < k; ++j) std::swap(ldl_(k, j), ldl_(p, j));
    for (int i = p + 1; i < n; ++i) std::swap(ldl_(i, k), ldl_(i, p));
    std::swap(ldl_(k, k), ldl_(p, p));
    for (int i = k + 1; i < p; ++i) std::swap(ldl_(i, k), ldl_(p, i));
  }

  // sum_j l_ij t_j for j < k, in the order of j.
  template <int k>
  double ordered_dot(int i, const std::array<double, k>& t) const {
    double sum = ldl_(i, 0) * t[0];
    for (int j = 1; j < k; ++j) sum += ldl_(i, j) * t[j];
    return sum;
  }

  template <int row>
  void forward(Vector& x) const {
    if constexpr (row < n) {
      x[row] -= halving_sum<0, row>([&](int j) { return ldl_(row, j) * x[j]; });
      forward<row + 1>(x);
    }
  }

  // Row n - 1 - done of L^T: the entries of L's column below the diagonal.
  template <int done>
  void backward(Vector& x) const {
    if constexpr (done < n) {
      constexpr int row = n - 1 - done;
      x[row] -= pairwise_lane_sum<row + 1, done>([&](int j) { return ldl_(j, row) * x[j]; });
      backward<done + 1>(x);
    }
  }

  Matrix ldl_;
  std::array<int, n> swap_{};
};

}  // namespace dualcap::controller::detail
