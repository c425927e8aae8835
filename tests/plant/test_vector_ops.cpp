// The integrator's own vector operations (plant/src/vector_ops.hpp) compute what SUNDIALS' serial
// ones compute, bit for bit, with the result aliasing an operand too.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <random>
#include <vector>

#include <nvector/nvector_serial.h>

#include "sundials_handles.hpp"
#include "vector_ops.hpp"

namespace dualcap::plant {
namespace {

constexpr sunindextype kLength = 24;  // the plant's state [q; qdot]
constexpr int kOperands = 6;

// The same values in two sets of vectors: SUNDIALS' serial operations and the replacements.
class VectorOps : public ::testing::Test {
 protected:
  void SetUp() override {
    SUNContext raw = nullptr;
    ASSERT_EQ(SUNContext_Create(nullptr, &raw), 0);
    context_.reset(raw);
    stock_template_.reset(N_VNew_Serial(kLength, context_.get()));
    fast_template_.reset(N_VNew_Serial(kLength, context_.get()));
    detail::install_fast_serial_ops(fast_template_.get());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> value(-3.0, 3.0);
    for (int i = 0; i < kOperands; ++i) {
      stock_.emplace_back(N_VClone(stock_template_.get()));
      fast_.emplace_back(N_VClone(fast_template_.get()));
      for (sunindextype j = 0; j < kLength; ++j) {
        const double v = j % 7 == 3 ? 0.0 : value(rng) * (j % 5 == 1 ? 1e-9 : 1.0);
        NV_Ith_S(stock_[i].get(), j) = v;
        NV_Ith_S(fast_[i].get(), j) = v;
      }
    }
  }

  static bool same_bits(N_Vector a, N_Vector b) {
    return std::memcmp(NV_DATA_S(a), NV_DATA_S(b), sizeof(realtype) * kLength) == 0;
  }
  void expect_all_same(const char* what) {
    for (int i = 0; i < kOperands; ++i) {
      EXPECT_TRUE(same_bits(stock_[i].get(), fast_[i].get())) << what << ", vector " << i;
    }
  }
  N_Vector s(int i) { return stock_[i].get(); }
  N_Vector f(int i) { return fast_[i].get(); }

  detail::ContextHandle context_;
  detail::VectorHandle stock_template_;
  detail::VectorHandle fast_template_;
  std::vector<detail::VectorHandle> stock_;
  std::vector<detail::VectorHandle> fast_;
};

TEST_F(VectorOps, TheReplacementsAreInstalledAndInheritedByClones) {
  EXPECT_NE(fast_template_->ops->nvscale, stock_template_->ops->nvscale);
  EXPECT_EQ(f(0)->ops->nvscale, fast_template_->ops->nvscale);
  EXPECT_EQ(f(0)->ops->nvlinearsum, stock_template_->ops->nvlinearsum);  // SUNDIALS' own
  EXPECT_NE(f(0)->ops->nvlinearcombination, nullptr);
  EXPECT_EQ(s(0)->ops->nvlinearcombination, nullptr);  // stock: N_VLinearCombination's fallback
}

TEST_F(VectorOps, LinearCombinationRoundsLikeSundials) {
  std::array<realtype, kOperands> c{0.1875, -0.31, 1.0 / 3.0, 0.7, -1.0, 1.0};
  for (int nvec = 1; nvec <= kOperands - 1; ++nvec) {
    std::array<N_Vector, kOperands> xs{};
    std::array<N_Vector, kOperands> xf{};
    for (int i = 0; i < nvec; ++i) {
      xs[i] = s(i);
      xf[i] = f(i);
    }
    ASSERT_EQ(N_VLinearCombination(nvec, c.data(), xs.data(), s(kOperands - 1)), 0);
    ASSERT_EQ(N_VLinearCombination(nvec, c.data(), xf.data(), f(kOperands - 1)), 0);
    expect_all_same("fresh result");
    // The result is the first operand, with c_0 = 1 (an accumulation) and c_0 != 1.
    for (const double c0 : {1.0, 0.45}) {
      c[0] = c0;
      ASSERT_EQ(N_VLinearCombination(nvec, c.data(), xs.data(), s(0)), 0);
      ASSERT_EQ(N_VLinearCombination(nvec, c.data(), xf.data(), f(0)), 0);
      expect_all_same("result is the first operand");
    }
  }
}

TEST_F(VectorOps, ScaleAndNormMatch) {
  for (const double c : {1.0, -1.0, 0.3}) {
    N_VScale(c, s(0), s(1));
    N_VScale(c, f(0), f(1));
    N_VScale(c, s(2), s(2));
    N_VScale(c, f(2), f(2));
    expect_all_same("scale");
  }
  EXPECT_EQ(N_VWrmsNorm(s(0), s(1)), N_VWrmsNorm(f(0), f(1)));
  EXPECT_GT(N_VWrmsNorm(f(0), f(1)), 0.0);  // not vacuous: the operands are not all zero
}

}  // namespace
}  // namespace dualcap::plant
