// Independent helpers for the controller-on-robot tests: base rates from momentum conservation
// and hand twists from finite differences of the tip kinematics (positions only).
#pragma once

#include <Eigen/Core>

#include "dualcap/plant/robot_model.hpp"

namespace dualcap::controller::testing {

using Twist6 = Eigen::Matrix<double, 6, 1>;  // [vx vy w] of hand 1, then of hand 2

// Table 2 pose (base at the origin, phi1 = [78 -90 -78] deg, phi2 = -phi1), built here from the
// paper rather than from the plant's initial-state helper.
plant::RobotVector table2_pose();

// Robot rates with the given joint rates and the base rates that give the robot the momentum
// `momentum` (momentum is linear in the rates: probe the base columns, then solve 3x3).
plant::RobotVector rates_with_momentum(const plant::RobotModel& model, const plant::RobotVector& q,
                                       const plant::JointVector& joint_rates,
                                       const plant::Momentum& momentum);

// Hand twists from central differences of the tip positions and link-3 angles along q + s qdot.
Twist6 hand_twists_by_differences(const plant::RobotModel& model, const plant::RobotVector& q,
                                  const plant::RobotVector& qdot, double step = 1e-6);

// Inertia the joints see with the base floating: H_m - H_bm^T H_b^-1 H_bm.
Eigen::Matrix<double, plant::kArmDof, plant::kArmDof> generalized_inertia(
    const plant::RobotKinematics& kin);

}  // namespace dualcap::controller::testing
