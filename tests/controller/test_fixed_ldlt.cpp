// The controller's fixed-size LDLT (controller/src/fixed_ldlt.hpp) against Eigen::LDLT: the same
// factors, pivots and solution bit for bit, so that the damped joint-rate commands of the grasp,
// and every trajectory, are the ones Eigen gave. If an Eigen upgrade changes its operation order,
// this fails first and names the entry.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "bit_difference.hpp"
#include "fixed_ldlt.hpp"

// A namespace of its own: a unity build compiles this beside test_fixed_lu.cpp.
namespace dualcap::controller::fixed_ldlt_test {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using detail::FixedLdlt;
using bitwise::first_difference;

// Empty when both give the same bits; otherwise what differs first.
std::string difference(const Matrix6& a, const Vector6& b) {
  const Eigen::LDLT<Matrix6> eigen(a);
  const FixedLdlt<6> ours(a);
  std::string first = first_difference(eigen.matrixLDLT(), ours.factors(), "factor");
  for (int k = 0; first.empty() && k < 6; ++k) {
    if (eigen.transpositionsP().indices()[k] != ours.pivot(k)) first = "pivot " + std::to_string(k);
  }
  if (first.empty()) first = first_difference(Vector6(eigen.solve(b)), ours.solve(b), "solution");
  return first;
}

TEST(FixedLdlt, GivesEigensFactorsPivotsAndSolutionBitForBit) {
  // Where Eigen's packets of doubles are not two wide (an AVX build), the controller uses
  // Eigen::LDLT itself and the order reproduced here is not Eigen's.
  if (!FixedLdlt<6>::matches_eigen) GTEST_SKIP() << "the controller uses Eigen::LDLT here";
  std::mt19937_64 rng(20261219);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-8, 8);
  std::uniform_int_distribution<int> kind(0, 2);
  for (int trial = 0; trial < 20000; ++trial) {
    const double scale = std::ldexp(1.0, exponent(rng));  // J*'s entries are metres
    Matrix6 j;
    for (int i = 0; i < 36; ++i) j.data()[i] = scale * entry(rng);
    Matrix6 a;
    switch (kind(rng)) {
      case 0:  // the controller's: J* J*^T with per-arm damping
        a = j * j.transpose();
        a.diagonal().head<3>().array() += scale * scale * std::abs(entry(rng));
        a.diagonal().tail<3>().array() += scale * scale * std::abs(entry(rng));
        break;
      case 1:  // semidefinite, rank 3: vanishing pivots late in the factorization
        a = j.leftCols<3>() * j.leftCols<3>().transpose();
        break;
      default:  // symmetric indefinite: pivots of both signs, exchanges at every step
        a = j + j.transpose();
        break;
    }
    Vector6 b;
    for (int i = 0; i < 6; ++i) b[i] = entry(rng);
    ASSERT_EQ(difference(a, b), "") << "trial " << trial;
  }
}

TEST(FixedLdlt, GivesEigensResultsWhereThePivotIsTiedZeroOrNotANumber) {
  if (!FixedLdlt<6>::matches_eigen) GTEST_SKIP() << "the controller uses Eigen::LDLT here";
  Vector6 b;
  b << 1.0, -2.0, 0.5, 3.0, -0.25, 4.0;
  const Matrix6 ties = Matrix6::Ones() + Matrix6::Identity();  // every diagonal entry equal
  EXPECT_EQ(difference(ties, b), "");
  EXPECT_EQ(difference(Matrix6::Zero(), b), "");  // a zero diagonal: Eigen stops at step 0

  Matrix6 zero_row = Matrix6::Identity() + 0.1 * Matrix6::Ones();  // a singular, undamped J* J*^T
  zero_row.row(2).setZero();
  zero_row.col(2).setZero();
  EXPECT_EQ(difference(zero_row, b), "");
  EXPECT_EQ(FixedLdlt<6>(zero_row).solve(b)[2], 0.0);  // the pseudo-inverse of D zeroes it

  Matrix6 zero_corner = Matrix6::Zero();  // step 0 pivots on a later entry; the rest is zero
  zero_corner(4, 4) = 2.0;
  EXPECT_EQ(difference(zero_corner, b), "");

  Matrix6 not_a_number = 2.0 * Matrix6::Identity();
  not_a_number(3, 1) = not_a_number(1, 3) = std::numeric_limits<double>::quiet_NaN();
  const Vector6 ours = FixedLdlt<6>(not_a_number).solve(b);
  const Vector6 eigen = Eigen::LDLT<Matrix6>(not_a_number).solve(b);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(std::isnan(ours[i]), std::isnan(eigen[i])) << i;
}

TEST(FixedLdlt, SolvesAndFactorsWhatItIsGiven) {
  // Independent of Eigen: P A P^T = L D L^T rebuilt from the factors, and A x = b.
  Matrix6 a = Matrix6::Constant(0.5) + 3.0 * Matrix6::Identity();  // symmetric positive definite
  a(2, 2) = 9.0;
  a(4, 1) = a(1, 4) = -1.0;
  const Vector6 b = Vector6::LinSpaced(6, 1.0, 6.0);
  const FixedLdlt<6> ldlt(a);
  EXPECT_LT((a * ldlt.solve(b) - b).norm(), 1e-13);
  EXPECT_EQ(ldlt.pivot(0), 2);  // the largest diagonal entry, 9, goes first
  const Matrix6 l = ldlt.factors().triangularView<Eigen::UnitLower>();
  const Matrix6 d = ldlt.factors().diagonal().asDiagonal();
  Matrix6 pap = a;
  for (int k = 0; k < 6; ++k) {
    pap.row(k).swap(pap.row(ldlt.pivot(k)));
    pap.col(k).swap(pap.col(ldlt.pivot(k)));
  }
  EXPECT_LT((l * d * l.transpose() - pap).norm(), 1e-12);
}

}  // namespace
}  // namespace dualcap::controller::fixed_ldlt_test
