#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <numbers>

#include "angles.hpp"
#include "dualcap/plant/robot_model.hpp"
#include "reference_kinematics.hpp"
#include "same_bits.hpp"

namespace dualcap::plant {
namespace {

using testing::reference_bodies;

using dualcap::testing::kDeg;
using dualcap::testing::same_bits;

TEST(Kinematics, Table2TipCentresFaceEachOtherAcrossTheTarget) {
  const PlantParameters p = PlantParameters::paper();
  const RobotModel model(p);
  RobotVector q = RobotVector::Zero();
  q.segment<3>(index::arm1) << 78 * kDeg, -90 * kDeg, -78 * kDeg;
  q.segment<3>(index::arm2) << -78 * kDeg, 90 * kDeg, 78 * kDeg;
  RobotKinematics kin;
  model.evaluate(q, RobotVector::Zero(), kin);

  // Hand calculation of docs/MODEL.md §2: links of arm 1 at 168, 78, 0 deg from the shoulder.
  const double x1 = -0.16 + 0.191 * std::cos(168 * kDeg) + 0.191 * std::cos(78 * kDeg) + 0.0619;
  const double y1 = 0.11 + 0.191 * std::sin(168 * kDeg) + 0.191 * std::sin(78 * kDeg);
  EXPECT_NEAR(kin.tips[0].pose_twist.position.x(), x1, 1e-14);
  EXPECT_NEAR(kin.tips[0].pose_twist.position.y(), y1, 1e-14);
  EXPECT_NEAR(kin.tips[1].pose_twist.position.x(), -x1, 1e-14);
  EXPECT_NEAR(kin.tips[1].pose_twist.position.y(), y1, 1e-14);
  // The published figures, to their four decimals.
  EXPECT_NEAR(kin.tips[0].pose_twist.position.x(), -0.2452, 5e-5);
  EXPECT_NEAR(kin.tips[0].pose_twist.position.y(), 0.3365, 5e-5);
  EXPECT_NEAR(kin.tips[1].pose_twist.position.x(), 0.2452, 5e-5);
  EXPECT_NEAR(kin.tips[1].pose_twist.position.y(), 0.3365, 5e-5);
  // Hands horizontal, facing each other: link 3 of arm 1 at 0 deg, of arm 2 at 180 deg.
  EXPECT_NEAR(std::remainder(kin.tips[0].pose_twist.angle, 2 * std::numbers::pi), 0.0, 1e-14);
  EXPECT_NEAR(std::cos(kin.tips[1].pose_twist.angle), -1.0, 1e-14);

  // Drawing joints: shoulders at the base's front corners, the last one is the tip centre.
  EXPECT_TRUE(kin.joints[0][0].isApprox(Vec2(-0.16, 0.11), 1e-15));
  EXPECT_TRUE(kin.joints[1][0].isApprox(Vec2(0.16, 0.11), 1e-15));
  EXPECT_EQ(kin.joints[0][3], kin.tips[0].pose_twist.position);
  EXPECT_NEAR((kin.joints[0][1] - kin.joints[0][0]).norm(), 0.191, 1e-15);
  EXPECT_NEAR((kin.joints[1][3] - kin.joints[1][2]).norm(), 0.0619, 1e-15);
  EXPECT_TRUE(kin.base_corners[2].isApprox(Vec2(0.16, 0.11), 1e-15));
  EXPECT_TRUE(kin.base_corners[0].isApprox(Vec2(-0.16, -0.11), 1e-15));
}

TEST(Kinematics, BaseCornersFollowTheBasePose) {
  const PlantParameters p = PlantParameters::paper();
  const RobotModel model(p);
  RobotVector q = RobotVector::Zero();
  q.head<3>() << 0.3, -0.2, 0.4;
  RobotKinematics kin;
  model.evaluate(q, RobotVector::Zero(), kin);
  // Opposite corners straddle the centre; adjacent ones are a width / a depth apart.
  EXPECT_TRUE((0.5 * (kin.base_corners[0] + kin.base_corners[2])).isApprox(Vec2(0.3, -0.2), 1e-14));
  EXPECT_NEAR((kin.base_corners[1] - kin.base_corners[0]).norm(), 0.32, 1e-14);
  EXPECT_NEAR((kin.base_corners[2] - kin.base_corners[1]).norm(), 0.22, 1e-14);
  const Vec2 width_axis = kin.base_corners[1] - kin.base_corners[0];
  EXPECT_NEAR(std::atan2(width_axis.y(), width_axis.x()), 0.4, 1e-14);
}

TEST(Kinematics, TipJacobianMatchesFiniteDifferencesOfTipPose) {
  const PlantParameters p = PlantParameters::paper();
  const RobotModel model(p);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const RobotVector q = testing::random_configuration(rng);
    RobotKinematics kin;
    model.evaluate(q, RobotVector::Zero(), kin);
    const double h = 1e-6;
    for (int i = 0; i < kRobotDof; ++i) {
      const auto plus = reference_bodies(p, q + h * RobotVector::Unit(i));
      const auto minus = reference_bodies(p, q - h * RobotVector::Unit(i));
      for (int k = 0; k < kArms; ++k) {
        const Vec2 dp = (plus.tip[k].position - minus.tip[k].position) / (2 * h);
        const double da = (plus.tip[k].angle - minus.tip[k].angle) / (2 * h);
        EXPECT_NEAR(kin.tips[k].jacobian(0, i), dp.x(), 1e-7) << "trial " << trial << " col " << i;
        EXPECT_NEAR(kin.tips[k].jacobian(1, i), dp.y(), 1e-7) << "trial " << trial << " col " << i;
        EXPECT_NEAR(kin.tips[k].jacobian(2, i), da, 1e-7) << "trial " << trial << " col " << i;
      }
    }
    // The pose itself agrees with the reference.
    const auto ref = reference_bodies(p, q);
    for (int k = 0; k < kArms; ++k) {
      EXPECT_TRUE(kin.tips[k].pose_twist.position.isApprox(ref.tip[k].position, 1e-14));
      EXPECT_NEAR(kin.tips[k].pose_twist.angle, ref.tip[k].angle, 1e-14);
    }
  }
}

TEST(Kinematics, TipTwistAndBiasAccelerationMatchFiniteDifferences) {
  // Along q(t) = q + t qdot (so qddot = 0) the tip acceleration is exactly Jdot qdot.
  const PlantParameters p = PlantParameters::paper();
  const RobotModel model(p);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const RobotVector q = testing::random_configuration(rng);
    const RobotVector qdot = testing::random_rates(rng, 2.0);
    RobotKinematics kin;
    model.evaluate(q, qdot, kin);
    const double h = 1e-4;
    const auto plus = reference_bodies(p, q + h * qdot);
    const auto mid = reference_bodies(p, q);
    const auto minus = reference_bodies(p, q - h * qdot);
    for (int k = 0; k < kArms; ++k) {
      const Vec2 v = (plus.tip[k].position - minus.tip[k].position) / (2 * h);
      const double w = (plus.tip[k].angle - minus.tip[k].angle) / (2 * h);
      const Vec2 a =
          (plus.tip[k].position - 2 * mid.tip[k].position + minus.tip[k].position) / (h * h);
      const double scale = 1.0 + a.norm();
      EXPECT_NEAR(kin.tips[k].pose_twist.velocity.x(), v.x(), 1e-7);
      EXPECT_NEAR(kin.tips[k].pose_twist.velocity.y(), v.y(), 1e-7);
      EXPECT_NEAR(kin.tips[k].pose_twist.angular_velocity, w, 1e-9);
      EXPECT_NEAR(kin.tips[k].bias_acceleration.x(), a.x(), 1e-6 * scale) << "trial " << trial;
      EXPECT_NEAR(kin.tips[k].bias_acceleration.y(), a.y(), 1e-6 * scale) << "trial " << trial;
      EXPECT_EQ(kin.tips[k].bias_acceleration.z(), 0.0);  // angles are linear in q
      EXPECT_GT(a.norm(), 1e-2);  // a genuinely curved path, not a vacuous check
    }
  }
}

// The controller's evaluation (RobotModel::evaluate_control) must give what it reads with the
// same bits as the full one: the FMU path and the in-process path are compared bit for bit.
TEST(Kinematics, ControlEvaluationMatchesTheFullOneBitForBit) {
  const RobotModel model(PlantParameters::paper());
  std::mt19937 random(14);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  for (int trial = 0; trial < 200; ++trial) {
    RobotVector q;
    RobotVector qdot;
    for (int i = 0; i < kRobotDof; ++i) {
      q[i] = angle(random);
      qdot[i] = angle(random);
    }
    RobotKinematics full;
    RobotKinematics control;
    control.mass_matrix.setConstant(7.0);  // whatever was there before
    for (TipKinematics& tip : control.tips) tip.bias_acceleration.setConstant(7.0);
    model.evaluate(q, qdot, full);
    model.evaluate_control(q, qdot, control);
    const Eigen::Matrix<double, 3, kRobotDof> full_rows = full.mass_matrix.topRows<3>();
    const Eigen::Matrix<double, 3, kRobotDof> control_rows = control.mass_matrix.topRows<3>();
    EXPECT_TRUE(same_bits(full_rows, control_rows)) << "trial " << trial;
    for (int k = 0; k < kArms; ++k) {
      const TipKinematics& a = full.tips[k];
      const TipKinematics& b = control.tips[k];
      EXPECT_TRUE(same_bits(a.jacobian, b.jacobian)) << "trial " << trial;
      EXPECT_TRUE((b.bias_acceleration.array() == 7.0).all()) << "left as it was";
      EXPECT_TRUE(same_bits(a.pose_twist.position, b.pose_twist.position)) << "trial " << trial;
      EXPECT_TRUE(same_bits(a.pose_twist.velocity, b.pose_twist.velocity)) << "trial " << trial;
      EXPECT_EQ(a.pose_twist.angle, b.pose_twist.angle);
      EXPECT_EQ(a.pose_twist.angular_velocity, b.pose_twist.angular_velocity);
    }
    const GeneralizedJacobian gf = model.generalized_jacobian(full, qdot);
    const GeneralizedJacobian gc = model.generalized_jacobian(control, qdot);
    EXPECT_TRUE(same_bits(gf.jstar, gc.jstar)) << "trial " << trial;
    EXPECT_TRUE(same_bits(gf.drift, gc.drift)) << "trial " << trial;
  }
}

}  // namespace
}  // namespace dualcap::plant
