#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "angles.hpp"
#include "dualcap/plant/robot_model.hpp"

namespace dualcap::plant {
namespace {

using dualcap::testing::kDeg;

TEST(PaperInitialState, Table2PositionsAndTargetAtTheMidpoint) {
  const PlantParameters p = PlantParameters::paper();
  const PlantState s = paper_initial_state(p, 3.0);
  EXPECT_TRUE(s.q.head<3>().isZero(0.0));
  const Eigen::Vector3d arm1(78 * kDeg, -90 * kDeg, -78 * kDeg);
  EXPECT_TRUE(s.q.segment<3>(index::arm1).isApprox(arm1, 1e-15));
  EXPECT_TRUE(s.q.segment<3>(index::arm2).isApprox(-arm1, 1e-15));
  EXPECT_NEAR(s.q[index::target_x], 0.0, 1e-15);
  EXPECT_NEAR(s.q[index::target_y], 0.3365, 5e-5);
  EXPECT_EQ(s.q[index::target_theta], 0.0);
  // At rest except the target's spin.
  EXPECT_TRUE(s.qdot.head<kRobotDof>().isZero(0.0));
  EXPECT_EQ(s.target().velocity, Vec2::Zero());
  EXPECT_EQ(s.target().angular_velocity, 3.0);

  const RobotModel model(p);
  RobotKinematics kin;
  model.evaluate(s.robot_q(), s.robot_qdot(), kin);
  EXPECT_NEAR(kin.tips[0].pose_twist.position.x(), -0.2452, 5e-5);
  EXPECT_NEAR(kin.tips[1].pose_twist.position.x(), 0.2452, 5e-5);
  // docs/MODEL.md §2: 0.0452 m from each tip sphere to the target surface.
  for (int k = 0; k < kArms; ++k) {
    const double gap = (kin.tips[k].pose_twist.position - s.target().position).norm() -
                       p.tip_radius - p.target.radius;
    EXPECT_NEAR(gap, 0.0452, 5e-5);
  }
}

class ApproachPhase : public ::testing::TestWithParam<double> {};

TEST_P(ApproachPhase, HandsApproachAtVhWithZeroRobotMomentum) {
  const double vh = GetParam();
  const PlantParameters p = PlantParameters::paper();
  const RobotModel model(p);
  const PlantState s = paper_initial_state(p, 3.0, vh);
  const PlantState rest = paper_initial_state(p, 3.0, 0.0);
  EXPECT_EQ(s.q, rest.q);  // the same Table 2 positions

  RobotKinematics kin;
  model.evaluate(s.robot_q(), s.robot_qdot(), kin);
  // Hand twists through the full tip jacobians, base rates included.
  const Eigen::Vector3d hand1 = kin.tips[0].jacobian * s.robot_qdot();
  const Eigen::Vector3d hand2 = kin.tips[1].jacobian * s.robot_qdot();
  EXPECT_NEAR(hand1.x(), vh, 1e-12);
  EXPECT_NEAR(hand1.y(), 0.0, 1e-12);
  EXPECT_NEAR(hand1.z(), 0.0, 1e-12);
  EXPECT_NEAR(hand2.x(), -vh, 1e-12);
  EXPECT_NEAR(hand2.y(), 0.0, 1e-12);
  EXPECT_NEAR(hand2.z(), 0.0, 1e-12);

  const Momentum m = model.momentum(s.robot_q(), s.robot_qdot());
  EXPECT_NEAR(m.linear.x(), 0.0, 1e-13);
  EXPECT_NEAR(m.linear.y(), 0.0, 1e-13);
  EXPECT_NEAR(m.angular, 0.0, 1e-13);
  // The joints really move, and the base reacts (it is not held).
  EXPECT_GT(s.qdot.segment<kArmDof>(index::arm1).norm(), vh);
  EXPECT_GT(s.qdot.head<3>().norm(), 1e-3 * vh);
  // The target is untouched.
  EXPECT_EQ(s.target().velocity, Vec2::Zero());
  EXPECT_EQ(s.target().angular_velocity, 3.0);
}

INSTANTIATE_TEST_SUITE_P(Table2Speeds, ApproachPhase, ::testing::Values(0.05, 0.1, 0.3));

TEST(PaperInitialState, RejectsNonFiniteArgumentsAndBadParameters) {
  const PlantParameters p = PlantParameters::paper();
  EXPECT_THROW(paper_initial_state(p, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_THROW(paper_initial_state(p, 3.0, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
  PlantParameters bad = p;
  bad.base.mass = -1.0;
  EXPECT_THROW(paper_initial_state(bad), std::invalid_argument);
}

}  // namespace
}  // namespace dualcap::plant
