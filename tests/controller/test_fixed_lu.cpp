// The controller's fixed-size LU (controller/src/fixed_lu.hpp) against Eigen::PartialPivLU: the
// same factors, determinant and solution bit for bit, so that the controller's joint-rate
// commands, and every trajectory, are the ones Eigen gave. If an Eigen upgrade changes its
// operation order, this fails first and names the entry.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "bit_difference.hpp"
#include "fixed_lu.hpp"

namespace dualcap::controller {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using detail::FixedLu;
using bitwise::bits;
using bitwise::first_difference;

// Empty when both give the same bits; otherwise what differs first.
std::string difference(const Matrix6& a, const Vector6& b) {
  const Eigen::PartialPivLU<Matrix6> eigen(a);
  const FixedLu<6> ours(a);
  std::string first = first_difference(eigen.matrixLU(), ours.factors(), "factor");
  if (first.empty() && bits(eigen.determinant()) != bits(ours.determinant())) first = "determinant";
  if (first.empty()) first = first_difference(Vector6(eigen.solve(b)), ours.solve(b), "solution");
  return first;
}

TEST(FixedLu, GivesEigensFactorsDeterminantAndSolutionBitForBit) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-8, 8);
  for (int trial = 0; trial < 20000; ++trial) {
    Matrix6 a;
    Vector6 b;
    const double scale = std::ldexp(1.0, exponent(rng));  // J*'s entries are metres, b m/s
    for (int i = 0; i < 36; ++i) a.data()[i] = scale * entry(rng);
    for (int i = 0; i < 6; ++i) b[i] = entry(rng);
    ASSERT_EQ(difference(a, b), "") << "trial " << trial;
  }
}

TEST(FixedLu, GivesEigensResultsWhereThePivotIsTiedZeroOrNotANumber) {
  Vector6 b;
  b << 1.0, -2.0, 0.5, 3.0, -0.25, 4.0;
  Matrix6 ties = Matrix6::Ones();  // every column's entries of equal size: the first one pivots
  ties.diagonal() << -1.0, 1.0, -1.0, 1.0, -1.0, 1.0;
  EXPECT_EQ(difference(ties, b), "");

  Matrix6 zero_column = Matrix6::Identity() + 0.1 * Matrix6::Ones();
  zero_column.col(2).setZero();  // an exactly singular J*: a zero pivot, no division
  EXPECT_EQ(difference(zero_column, b), "");
  EXPECT_EQ(FixedLu<6>(zero_column).determinant(), 0.0);

  Matrix6 rank_one = Vector6::LinSpaced(6, 1.0, 6.0) * Vector6::LinSpaced(6, -1.0, 1.0).transpose();
  EXPECT_EQ(difference(rank_one, b), "");

  Matrix6 not_a_number = Matrix6::Identity();
  not_a_number(3, 1) = std::numeric_limits<double>::quiet_NaN();
  const FixedLu<6> lu(not_a_number);
  const Eigen::PartialPivLU<Matrix6> eigen(not_a_number);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(std::isnan(lu.solve(b)[i]), std::isnan(eigen.solve(b)[i])) << i;
  }
}

TEST(FixedLu, SolvesAndFactorsWhatItIsGiven) {
  // Independent of Eigen: P A = L U rebuilt from the factors, and A x = b.
  Matrix6 a;
  a << 4, 1, 0, 2, 0, 1,  //
      1, 3, 1, 0, 0, 0,   //
      0, 1, 5, 1, 2, 0,   //
      8, 0, 1, 6, 1, 0,   //
      0, 0, 2, 1, 7, 1,   //
      1, 0, 0, 0, 1, 3;
  Vector6 b;
  b << 1, 2, 3, 4, 5, 6;
  const FixedLu<6> lu(a);
  EXPECT_LT((a * lu.solve(b) - b).norm(), 1e-13);
  const Matrix6 l = lu.factors().triangularView<Eigen::UnitLower>();
  const Matrix6 u = lu.factors().triangularView<Eigen::Upper>();
  EXPECT_NEAR(lu.determinant(), a.determinant(), 1e-10 * std::abs(a.determinant()));
  EXPECT_NEAR(std::abs(lu.determinant()), std::abs(u.diagonal().prod()), 1e-12);
  // Row 3 (entry 8) is the first column's pivot: it becomes U's first row.
  EXPECT_EQ(u.row(0), a.row(3));
  // L U is A with its rows exchanged: each of its rows is a different row of A.
  const Matrix6 product = l * u;
  std::array<bool, 6> used{};
  for (int r = 0; r < 6; ++r) {
    int match = -1;
    for (int s = 0; s < 6; ++s) {
      if (!used[s] && (product.row(r) - a.row(s)).norm() < 1e-12) match = s;
    }
    ASSERT_GE(match, 0) << "row " << r << " of L U is no unused row of A";
    used[match] = true;
  }
}

}  // namespace
}  // namespace dualcap::controller
