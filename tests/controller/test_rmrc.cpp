// Resolved motion rate control (docs/MODEL.md §4): the joint-rate command, applied with the robot's
// momentum conserved, moves the hands at the commanded twist (Eqs. 23-26), drift included.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>
#include <stdexcept>

#include "dualcap/controller/capture_controller.hpp"
#include "robot_fixtures.hpp"

namespace dualcap::controller {
namespace {

using testing::Twist6;

// A robot after some impacts: perturbed pose, moving joints, non-zero momentum.
struct MovingRobot {
  plant::RobotVector q;
  plant::RobotVector qdot;
  plant::Momentum momentum{Vec2(0.12, -0.05), 0.04};
};

MovingRobot moving_robot(const plant::RobotModel& model) {
  MovingRobot r;
  r.q = testing::table2_pose();
  r.q.head<3>() << 0.01, -0.02, 0.15;
  r.q.tail<plant::kArmDof>() += plant::JointVector(0.1, -0.05, 0.08, -0.12, 0.04, 0.02);
  const plant::JointVector rates(0.2, -0.1, 0.05, -0.3, 0.15, 0.1);
  r.qdot = testing::rates_with_momentum(model, r.q, rates, r.momentum);
  return r;
}

// The hand twists that result if the joints switch to `joint_rates` by internal torques alone
// (momentum unchanged), measured from the tip kinematics.
Twist6 resulting_twist(const plant::RobotModel& model, const MovingRobot& r,
                       const plant::JointVector& joint_rates) {
  const plant::RobotVector qdot = testing::rates_with_momentum(model, r.q, joint_rates, r.momentum);
  return testing::hand_twists_by_differences(model, r.q, qdot);
}

Twist6 commanded(const ControllerOutputs& out) {
  Twist6 t = Twist6::Zero();
  t.segment<2>(0) = out.hand_velocity_command[0];
  t.segment<2>(3) = out.hand_velocity_command[1];
  return t;
}

ControllerInputs inputs_for(const MovingRobot& r) {
  ControllerInputs in;
  in.q = r.q;
  in.qdot = r.qdot;
  in.target.position = Vec2(0.02, 0.33);
  in.target.velocity = Vec2(0.03, 0.06);
  return in;
}

TEST(ResolvedMotionRateControl, ApproachCommandsOpposingHandVelocities) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  const plant::RobotModel model(params);
  const MovingRobot r = moving_robot(model);
  ControllerParameters cp;
  cp.approach_speed = 0.15;
  CaptureController controller(params, cp);
  const ControllerOutputs out = controller.step(inputs_for(r));
  EXPECT_EQ(out.sequence.phase, Phase::approach);
  EXPECT_EQ(out.hand_velocity_command[0], Vec2(0.15, 0.0));
  EXPECT_EQ(out.hand_velocity_command[1], Vec2(-0.15, 0.0));
  const Twist6 achieved = resulting_twist(model, r, out.joint_rate_command);
  EXPECT_LT((achieved - commanded(out)).norm(), 1e-8) << achieved.transpose();
}

TEST(ResolvedMotionRateControl, TrackingArmFollowsThePathLawWhileTheOtherHolds) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  const plant::RobotModel model(params);
  const MovingRobot r = moving_robot(model);
  plant::RobotKinematics kin;
  model.evaluate(r.q, r.qdot, kin);
  for (int arm : {0, 1}) {
    CaptureController controller(params, ControllerParameters{});
    SequenceState s;
    s.phase = Phase::tracking;
    s.tracking_arm = arm;
    s.last_contact_arm = 1 - arm;
    controller.set_sequence_state(s);
    const ControllerInputs in = inputs_for(r);
    const ControllerOutputs out = controller.step(in);
    ASSERT_EQ(out.sequence.phase, Phase::tracking);
    const auto a = static_cast<std::size_t>(arm);
    const PathTrackingResult law =
        track_target_path(controller.parameters().tracking, kin.tips[a].pose_twist.position,
                          in.target.position, in.target.velocity);
    EXPECT_GT(law.hand_speed, 0.01);
    EXPECT_LT((out.hand_velocity_command[a] - law.hand_velocity).norm(), 1e-15);
    EXPECT_LT((out.confluence_point - law.confluence_point).norm(), 1e-15);
    EXPECT_EQ(out.hand_velocity_command[1 - a], Vec2::Zero());
    const Twist6 achieved = resulting_twist(model, r, out.joint_rate_command);
    EXPECT_LT((achieved - commanded(out)).norm(), 1e-8) << "arm " << arm;
  }
}

TEST(ResolvedMotionRateControl, InContactBothHandsHoldAgainstTheDrift) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  const plant::RobotModel model(params);
  const MovingRobot r = moving_robot(model);
  CaptureController controller(params, ControllerParameters{});
  ControllerInputs in = inputs_for(r);
  in.in_contact = {false, true};
  const ControllerOutputs out = controller.step(in);
  EXPECT_EQ(out.sequence.phase, Phase::contact);
  EXPECT_EQ(commanded(out), Twist6::Zero());
  // Holding still needs joint motion: the base drifts with the impacts' momentum.
  EXPECT_GT(out.joint_rate_command.norm(), 0.05);
  const Twist6 achieved = resulting_twist(model, r, out.joint_rate_command);
  EXPECT_LT(achieved.norm(), 1e-8) << achieved.transpose();
  // Dropping the drift term would leave the hands moving.
  const Twist6 coasting = resulting_twist(model, r, plant::JointVector::Zero());
  EXPECT_GT(coasting.norm(), 0.05);
}

TEST(ResolvedMotionRateControl, TorqueIsTheSaturatedJointRateServo) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  const plant::RobotModel model(params);
  const MovingRobot r = moving_robot(model);
  ControllerParameters cp;
  cp.joint_rate_gain = 3.0;
  cp.max_joint_torque = 0.4;
  CaptureController controller(params, cp);
  ControllerInputs in = inputs_for(r);
  in.qdot[plant::index::arm1 + 1] += 10.0;  // one joint far too fast: saturates
  const ControllerOutputs out = controller.step(in);
  for (int j = 0; j < plant::kArmDof; ++j) {
    const double raw = 3.0 * (out.joint_rate_command[j] - in.qdot[plant::index::arm1 + j]);
    EXPECT_DOUBLE_EQ(out.joint_torque[j], std::clamp(raw, -0.4, 0.4)) << "joint " << j;
  }
  EXPECT_DOUBLE_EQ(out.joint_torque[1], -0.4);
}

// Signed determinant of the generalized Jacobian (full, or arm 1's block) with arm 1's elbow at
// `elbow`, straight from the plant: the reference the controller's measures are checked against.
double jstar_determinant(const plant::RobotModel& model, MovingRobot r, double elbow, bool block) {
  r.q[plant::index::arm1 + 1] = elbow;
  plant::RobotKinematics kin;
  model.evaluate(r.q, plant::RobotVector::Zero(), kin);
  const plant::GeneralizedJacobian g = model.generalized_jacobian(kin, plant::RobotVector::Zero());
  return block ? g.jstar.block<3, 3>(0, 0).determinant() : g.jstar.determinant();
}

double bisect_root(const std::function<double(double)>& f, double lo, double hi) {
  EXPECT_LT(f(lo) * f(hi), 0.0) << "no sign change in [" << lo << ", " << hi << "]";
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

ControllerOutputs step_at_elbow(const plant::PlantParameters& params,
                                const ControllerParameters& cp, MovingRobot& r, double elbow) {
  const plant::RobotModel model(params);
  r.q[plant::index::arm1 + 1] = elbow;
  r.qdot = testing::rates_with_momentum(model, r.q, plant::JointVector::Zero(), r.momentum);
  return CaptureController(params, cp).step(inputs_for(r));
}

ControllerParameters undamped_parameters() {
  ControllerParameters cp;
  cp.manipulability_threshold = 0.0;
  return cp;
}

// Arm 1's own block J*_11 is singular close to the stretched elbow (shifted from phi2 = 0 by the
// base's recoil). The controller reports it and damps.
TEST(ResolvedMotionRateControl, BlockSingularityIsReportedAndDamped) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  const plant::RobotModel model(params);
  MovingRobot r = moving_robot(model);
  const double elbow =
      bisect_root([&](double e) { return jstar_determinant(model, r, e, true); }, -0.1, 0.1);
  const ControllerOutputs out = step_at_elbow(params, ControllerParameters{}, r, elbow);
  EXPECT_LT(out.manipulability[0], 1e-12);
  EXPECT_LT(out.effective_manipulability[0], 1e-12);
  EXPECT_GT(out.manipulability[1], 1e-2);
  EXPECT_TRUE(out.joint_rate_command.allFinite());
  EXPECT_TRUE(out.joint_torque.allFinite());
  // Far from the singularity the block measure is the |det| of the plant's block.
  const ControllerOutputs nominal = step_at_elbow(params, ControllerParameters{}, r, -1.2);
  EXPECT_NEAR(nominal.manipulability[0], std::abs(jstar_determinant(model, r, -1.2, true)), 1e-15);
}

// The full J* is singular where both arms' blocks are regular: the base couples the arms. The
// block measure alone misses it; the effective one (Schur complement) does not.
TEST(ResolvedMotionRateControl, CoupledSingularityIsCaughtByTheEffectiveManipulability) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  const plant::RobotModel model(params);
  MovingRobot r = moving_robot(model);
  const double elbow =
      bisect_root([&](double e) { return jstar_determinant(model, r, e, false); }, 0.05, 0.2);
  const ControllerParameters defaults;
  const ControllerOutputs damped = step_at_elbow(params, defaults, r, elbow);
  EXPECT_GT(damped.manipulability[0], defaults.manipulability_threshold / 4.0);
  EXPECT_GT(damped.manipulability[1], defaults.manipulability_threshold);
  EXPECT_LT(damped.effective_manipulability[0], 1e-9);
  EXPECT_TRUE(damped.joint_rate_command.allFinite());
  // Bounded by the damping: at most |xdot_d - drift| / (2 lambda0) per damped direction.
  EXPECT_LT(damped.joint_rate_command.norm(), 50.0);
  // The exact inverse a little off the singular pose already asks for far more.
  const ControllerOutputs exact = step_at_elbow(params, undamped_parameters(), r, elbow + 1e-4);
  EXPECT_GT(exact.joint_rate_command.norm(), 10.0 * damped.joint_rate_command.norm());
}

TEST(ResolvedMotionRateControl, DampingRampsInContinuouslyAndSparesTheRegularArm) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  const plant::RobotModel model(params);
  MovingRobot r = moving_robot(model);
  const ControllerOutputs undamped = step_at_elbow(params, undamped_parameters(), r, -0.05);
  const double w = undamped.effective_manipulability[0];
  ASSERT_GT(w, 0.0);
  ASSERT_GT(undamped.effective_manipulability[1], 10.0 * w);
  const Twist6 undamped_twist = resulting_twist(model, r, undamped.joint_rate_command);
  EXPECT_LT((undamped_twist - commanded(undamped)).norm(), 1e-7);

  // Threshold just above w: the ramp has barely started, the command is (almost) exact.
  ControllerParameters barely;
  barely.manipulability_threshold = w * (1.0 + 1e-6);
  const ControllerOutputs ramp_start = step_at_elbow(params, barely, r, -0.05);
  EXPECT_LT((ramp_start.joint_rate_command - undamped.joint_rate_command).norm(),
            1e-6 * undamped.joint_rate_command.norm());

  // Threshold well above arm 1's (but below arm 2's) measure: arm 1 is damped, arm 2 is not.
  ControllerParameters damped_params;
  damped_params.manipulability_threshold = 0.5 * undamped.effective_manipulability[1];
  damped_params.singularity_damping = 0.05;
  const ControllerOutputs damped = step_at_elbow(params, damped_params, r, -0.05);
  EXPECT_TRUE(damped.joint_rate_command.allFinite());
  EXPECT_LT(damped.joint_rate_command.norm(), undamped.joint_rate_command.norm());
  const Twist6 damped_twist = resulting_twist(model, r, damped.joint_rate_command);
  EXPECT_GT((damped_twist - commanded(damped)).head<3>().norm(), 1e-4);
  // J* J*^T y = rhs - Lambda y: arm 2's rows, undamped, stay exact.
  EXPECT_LT((damped_twist - commanded(damped)).tail<3>().norm(), 1e-8);
}

// Sweeping arm 1's elbow through both singularities in the approach phase: the default damping
// keeps the joint-rate command bounded; the exact inverse does not.
TEST(ResolvedMotionRateControl, DefaultDampingBoundsTheCommandThroughTheSingularities) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  const plant::RobotModel model(params);
  MovingRobot r = moving_robot(model);
  ControllerParameters defaults;
  defaults.approach_speed = 0.1;
  ControllerParameters exact = undamped_parameters();
  exact.approach_speed = 0.1;
  double worst_damped = 0.0, worst_exact = 0.0;
  for (double elbow = -0.3; elbow <= 0.3; elbow += 1e-3) {
    worst_damped =
        std::max(worst_damped, step_at_elbow(params, defaults, r, elbow).joint_rate_command.norm());
    worst_exact =
        std::max(worst_exact, step_at_elbow(params, exact, r, elbow).joint_rate_command.norm());
  }
  const double nominal = step_at_elbow(params, defaults, r, -1.2).joint_rate_command.norm();
  std::cout << "elbow sweep |phidot_d|: nominal " << nominal << ", damped max " << worst_damped
            << ", exact max " << worst_exact << " rad/s\n";
  EXPECT_LT(worst_damped, 20.0 * nominal);
  EXPECT_GT(worst_exact, 100.0 * nominal);
}

TEST(ResolvedMotionRateControl, ExactSingularityWithoutDampingStaysFinite) {
  const plant::PlantParameters params = plant::PlantParameters::paper();
  const plant::RobotModel model(params);
  MovingRobot r = moving_robot(model);
  const double elbow =
      bisect_root([&](double e) { return jstar_determinant(model, r, e, false); }, 0.05, 0.2);
  for (double damping : {0.0, 1e-3}) {
    ControllerParameters cp = undamped_parameters();
    cp.singularity_damping = damping;
    const ControllerOutputs out = step_at_elbow(params, cp, r, elbow);
    EXPECT_TRUE(out.joint_rate_command.allFinite()) << damping;
    EXPECT_TRUE(out.joint_torque.allFinite()) << damping;
  }
}

TEST(CaptureController, RejectsBadParameters) {
  ControllerParameters cp;
  cp.max_joint_torque = 0.0;
  EXPECT_THROW(CaptureController(plant::PlantParameters::paper(), cp), std::invalid_argument);
}

}  // namespace
}  // namespace dualcap::controller
