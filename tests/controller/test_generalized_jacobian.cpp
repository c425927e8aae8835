// The generalized Jacobian the controller inverts (Umetani & Yoshida): on a free-floating base
// with the robot's momentum held, J* phidot + drift must be the hands' actual motion.
#include <gtest/gtest.h>

#include <random>

#include "dualcap/plant/robot_model.hpp"
#include "robot_fixtures.hpp"

namespace dualcap::controller {
namespace {

using testing::Twist6;

struct Case {
  plant::RobotVector q;
  plant::JointVector joint_rates;
  plant::Momentum momentum;
};

std::vector<Case> cases() {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> angle(-0.3, 0.3), rate(-0.5, 0.5), mom(-0.3, 0.3);
  std::vector<Case> out;
  for (int i = 0; i < 20; ++i) {
    Case c;
    c.q = testing::table2_pose();
    if (i > 0) {  // i = 0: the Table 2 pose itself
      for (int j = 0; j < plant::kRobotDof; ++j) c.q[j] += angle(rng);
    }
    for (int j = 0; j < plant::kArmDof; ++j) c.joint_rates[j] = rate(rng);
    if (i % 2 == 1) c.momentum = {Vec2(mom(rng), mom(rng)), mom(rng)};  // after impacts
    out.push_back(c);
  }
  return out;
}

TEST(GeneralizedJacobian, PredictsHandMotionOnAFreeFloatingBase) {
  const plant::RobotModel model(plant::PlantParameters::paper());
  plant::RobotKinematics kin;
  int with_momentum = 0;
  for (const Case& c : cases()) {
    const plant::RobotVector qdot =
        testing::rates_with_momentum(model, c.q, c.joint_rates, c.momentum);
    // The set-up really has the intended momentum.
    const plant::Momentum m = model.momentum(c.q, qdot);
    ASSERT_NEAR(m.linear.x(), c.momentum.linear.x(), 1e-12);
    ASSERT_NEAR(m.linear.y(), c.momentum.linear.y(), 1e-12);
    ASSERT_NEAR(m.angular, c.momentum.angular, 1e-12);

    model.evaluate(c.q, qdot, kin);
    const plant::GeneralizedJacobian g = model.generalized_jacobian(kin, qdot);
    const Twist6 predicted = g.jstar * c.joint_rates + g.drift;
    const Twist6 measured = testing::hand_twists_by_differences(model, c.q, qdot);
    EXPECT_LT((predicted - measured).norm(), 1e-7 * (1.0 + measured.norm()))
        << "predicted " << predicted.transpose() << "\nmeasured  " << measured.transpose();

    // Without momentum there is no drift; with it, the drift is the whole hand motion at rest
    // joints.
    if (c.momentum.linear.norm() == 0.0 && c.momentum.angular == 0.0) {
      EXPECT_LT(g.drift.norm(), 1e-12);
    } else {
      ++with_momentum;
      const plant::RobotVector coasting =
          testing::rates_with_momentum(model, c.q, plant::JointVector::Zero(), c.momentum);
      const Twist6 drift_measured = testing::hand_twists_by_differences(model, c.q, coasting);
      EXPECT_GT(drift_measured.norm(), 1e-3);
      EXPECT_LT((g.drift - drift_measured).norm(), 1e-7 * (1.0 + drift_measured.norm()));
    }
  }
  EXPECT_EQ(with_momentum, 10);
}

TEST(GeneralizedJacobian, DiffersFromTheFixedBaseJacobian) {
  // A free-floating base recoils: J* must not be the fixed-base J_m (else the test above would
  // not need momentum conservation at all).
  const plant::RobotModel model(plant::PlantParameters::paper());
  plant::RobotKinematics kin;
  const plant::RobotVector q = testing::table2_pose();
  model.evaluate(q, plant::RobotVector::Zero(), kin);
  const plant::GeneralizedJacobian g = model.generalized_jacobian(kin, plant::RobotVector::Zero());
  Eigen::Matrix<double, 6, plant::kArmDof> fixed_base;
  fixed_base.topRows<3>() = kin.tips[0].jacobian.rightCols<plant::kArmDof>();
  fixed_base.bottomRows<3>() = kin.tips[1].jacobian.rightCols<plant::kArmDof>();
  EXPECT_GT((g.jstar - fixed_base).norm(), 0.01 * fixed_base.norm());
}

}  // namespace
}  // namespace dualcap::controller
