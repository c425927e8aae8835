// LU factorization with partial pivoting of a fixed-size square matrix, PA = LU.
//
// Why not Eigen::PartialPivLU: for a fixed 6x6 Eigen factors through a Ref of run-time size, so
// every loop has run-time bounds; that was 1.7 k instructions per controller step, its largest
// single cost. Here every loop length is known at compile time.
//
// The arithmetic is Eigen 3.4's, operation for operation, so that the results are the same bits
// and moving to this class changed no trajectory (tests/controller/test_fixed_lu.cpp compares
// factors, determinants and solves with Eigen's bit for bit): the pivot is the first entry of
// largest magnitude in the column, the column below it is divided by it, the trailing block gets
// the rank-one update a_ij -= u_j l_i; the determinant multiplies the diagonal in Eigen's
// halving order, and the triangular solves subtract sums taken in that order too.
#pragma once

#include <array>
#include <cmath>
#include <utility>

#include <Eigen/Core>

#include "eigen_reductions.hpp"

namespace dualcap::controller::detail {

template <int n>
class FixedLu {
 public:
  using Matrix = Eigen::Matrix<double, n, n>;
  using Vector = Eigen::Matrix<double, n, 1>;

  explicit FixedLu(const Matrix& a) : lu_(a) {
    eliminate<0>();
    swap_[n - 1] = n - 1;
  }

  double determinant() const {
    const double diagonal_product = halving_reduce<0, n>(
        [this](int i) { return lu_(i, i); }, [](double x, double y) { return x * y; });
    bool odd = false;  // an odd number of row exchanges changes the determinant's sign
    for (int k = 0; k < n; ++k) odd = odd != (swap_[k] != k);
    return (odd ? -1.0 : 1.0) * diagonal_product;
  }

  // x with A x = b: b permuted, then L (unit diagonal) forwards, U backwards.
  Vector solve(const Vector& b) const {
    Vector x = b;
    for (int k = 0; k < n; ++k) std::swap(x[k], x[swap_[k]]);
    forward<1>(x);
    backward<0>(x);
    return x;
  }

  const Matrix& factors() const { return lu_; }  // L below the diagonal (unit), U on and above

 private:
  // Step k of the elimination; a template so that every loop below has a fixed trip count.
  template <int k>
  void eliminate() {
    if constexpr (k + 1 < n) {
      int pivot = k;
      double biggest = std::abs(lu_(k, k));
      for (int i = k + 1; i < n; ++i) {
        const double size = std::abs(lu_(i, k));
        if (size > biggest) {
          biggest = size;
          pivot = i;
        }
      }
      swap_[k] = pivot;
      if (biggest != 0.0) {
        if (pivot != k) lu_.row(k).swap(lu_.row(pivot));
        for (int i = k + 1; i < n; ++i) lu_(i, k) /= lu_(k, k);
      }
      for (int j = k + 1; j < n; ++j) {
        for (int i = k + 1; i < n; ++i) lu_(i, j) -= lu_(k, j) * lu_(i, k);
      }
      eliminate<k + 1>();
    }
  }

  template <int row>
  void forward(Vector& x) const {
    if constexpr (row < n) {
      x[row] -= halving_sum<0, row>([&](int j) { return lu_(row, j) * x[j]; });
      forward<row + 1>(x);
    }
  }

  template <int done>
  void backward(Vector& x) const {
    if constexpr (done < n) {
      constexpr int row = n - 1 - done;
      if constexpr (done > 0) {
        x[row] -= halving_sum<row + 1, done>([&](int j) { return lu_(row, j) * x[j]; });
      }
      x[row] /= lu_(row, row);
      backward<done + 1>(x);
    }
  }

  Matrix lu_;
  std::array<int, n> swap_{};  // row k was exchanged with row swap_[k] at step k (k: none)
};

}  // namespace dualcap::controller::detail
