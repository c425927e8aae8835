#include <gtest/gtest.h>

#include <Eigen/LU>

#include "dualcap/plant/robot_model.hpp"
#include "reference_kinematics.hpp"

namespace dualcap::plant {
namespace {

using HandTwists = Eigen::Matrix<double, 6, 1>;

HandTwists hand_twists(const RobotKinematics& kin) {
  HandTwists x;
  for (int k = 0; k < kArms; ++k) {
    x.segment<2>(3 * k) = kin.tips[k].pose_twist.velocity;
    x[3 * k + 2] = kin.tips[k].pose_twist.angular_velocity;
  }
  return x;
}

TEST(GeneralizedJacobian, HandTwistsAreJstarTimesJointRatesPlusDrift) {
  const RobotModel model(PlantParameters::paper());
  std::mt19937 rng(21);
  for (int trial = 0; trial < 30; ++trial) {
    const RobotVector q = testing::random_configuration(rng);
    const RobotVector qdot = testing::random_rates(rng);  // arbitrary base rates: momentum != 0
    RobotKinematics kin;
    model.evaluate(q, qdot, kin);
    const GeneralizedJacobian g = model.generalized_jacobian(kin, qdot);
    const HandTwists expected = hand_twists(kin);
    EXPECT_LT((g.jstar * qdot.tail<kArmDof>() + g.drift - expected).norm(),
              1e-12 * (1 + expected.norm()))
        << "trial " << trial;
    EXPECT_GT(g.drift.norm(), 1e-3);  // the drift term is really exercised
  }
}

// Free floating from rest: the base moves so that linear and angular momentum stay zero.
// The base rates are found from RobotModel::momentum alone (linear in the rates), the tip
// motion from finite differences of the reference kinematics: neither uses H or J*.
TEST(GeneralizedJacobian, PredictsFreeFloatingTipMotionFromJointRates) {
  const PlantParameters p = PlantParameters::paper();
  const RobotModel model(p);
  std::mt19937 rng(22);
  for (int trial = 0; trial < 30; ++trial) {
    const RobotVector q = testing::random_configuration(rng);
    const JointVector phidot = testing::random_rates(rng).tail<kArmDof>();

    const auto momentum_vector = [&](const RobotVector& qdot) {
      const Momentum m = model.momentum(q, qdot);
      return Eigen::Vector3d(m.linear.x(), m.linear.y(), m.angular);
    };
    RobotVector joints_only = RobotVector::Zero();
    joints_only.tail<kArmDof>() = phidot;
    Eigen::Matrix3d per_base_rate;
    for (int i = 0; i < 3; ++i) per_base_rate.col(i) = momentum_vector(RobotVector::Unit(i));
    RobotVector qdot = joints_only;
    qdot.head<3>() = -per_base_rate.lu().solve(momentum_vector(joints_only));
    ASSERT_LT(momentum_vector(qdot).norm(), 1e-12);

    const double h = 1e-6;
    const auto plus = testing::reference_bodies(p, q + h * qdot);
    const auto minus = testing::reference_bodies(p, q - h * qdot);
    HandTwists measured;
    for (int k = 0; k < kArms; ++k) {
      measured.segment<2>(3 * k) = (plus.tip[k].position - minus.tip[k].position) / (2 * h);
      measured[3 * k + 2] = (plus.tip[k].angle - minus.tip[k].angle) / (2 * h);
    }

    RobotKinematics kin;
    model.evaluate(q, qdot, kin);
    const GeneralizedJacobian g = model.generalized_jacobian(kin, qdot);
    EXPECT_LT(g.drift.norm(), 1e-12);
    EXPECT_LT((g.jstar * phidot - measured).norm(), 1e-7 * (1 + measured.norm()))
        << "trial " << trial;
  }
}

TEST(GeneralizedJacobian, ArmsCoupleThroughTheFloatingBase) {
  const PlantParameters p = PlantParameters::paper();
  const RobotModel model(p);
  const PlantState start = paper_initial_state(p);
  RobotKinematics kin;
  model.evaluate(start.robot_q(), RobotVector::Zero(), kin);
  const GeneralizedJacobian g = model.generalized_jacobian(kin, RobotVector::Zero());
  // Arm 1's joints move hand 2 (through the base reaction) and vice versa.
  EXPECT_GT(g.jstar.block(3, 0, 3, 3).norm(), 1e-3);
  EXPECT_GT(g.jstar.block(0, 3, 3, 3).norm(), 1e-3);
  // A heavy base makes the generalized jacobian tend to the fixed-base one.
  PlantParameters heavy = p;
  heavy.base.mass *= 1e8;
  heavy.base.inertia *= 1e8;
  const RobotModel fixed(heavy);
  fixed.evaluate(start.robot_q(), RobotVector::Zero(), kin);
  const GeneralizedJacobian gf = fixed.generalized_jacobian(kin, RobotVector::Zero());
  EXPECT_LT(gf.jstar.block(3, 0, 3, 3).norm(), 1e-7);
  Eigen::Matrix<double, 6, kArmDof> fixed_base;
  fixed_base << kin.tips[0].jacobian.rightCols<kArmDof>(),
      kin.tips[1].jacobian.rightCols<kArmDof>();
  EXPECT_LT((gf.jstar - fixed_base).norm(), 1e-7);
}

}  // namespace
}  // namespace dualcap::plant
