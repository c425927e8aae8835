// Kinematics and dynamics of the planar free-floating dual-arm robot (Eq. 1).
#pragma once

#include <array>

#include <Eigen/Core>

#include "dualcap/plant/parameters.hpp"
#include "dualcap/plant/state.hpp"

namespace dualcap::plant {

using TipJacobian = Eigen::Matrix<double, 3, kRobotDof>;  // rows: vx, vy, omega of the tip

struct TipKinematics {
  // Tip-sphere centre; angle (absolute direction of link 3, 90 deg + theta_b + sum phi, not
  // wrapped) and angular velocity of link 3.
  BodyState2 pose_twist;
  TipJacobian jacobian = TipJacobian::Zero();  // [J_b^k  J_m^k] over the robot coordinates
  Eigen::Vector3d bias_acceleration = Eigen::Vector3d::Zero();  // Jdot * qdot
};

// Everything one evaluation at (q, qdot) yields; filled in place, no allocation.
struct RobotKinematics {
  RobotMatrix mass_matrix = RobotMatrix::Identity();  // H of Eq. (1), robot part
  RobotVector velocity_terms = RobotVector::Zero();   // c of Eq. (1)
  std::array<TipKinematics, kArms> tips{};
  // Joint positions for drawing: shoulder, elbow, wrist, tip-sphere centre.
  std::array<std::array<Vec2, kLinksPerArm + 1>, kArms> joints{};
  // Base rectangle, counter-clockwise from the rear left: (-w/2, -d/2), (w/2, -d/2), (w/2, d/2),
  // (-w/2, d/2) in the base frame.
  std::array<Vec2, 4> base_corners{};
};

struct Momentum {
  Vec2 linear = Vec2::Zero();  // kg m/s
  double angular = 0.0;        // kg m^2/s about the inertial origin
};

// Generalized Jacobian of the free-floating robot (Umetani & Yoshida): hand twists of both arms
// as functions of the joint rates at the current generalized base momentum.
//   xdot_h = J* phidot + drift,   J* = J_m - J_b H_b^-1 H_bm,   drift = J_b H_b^-1 M_b
struct GeneralizedJacobian {
  Eigen::Matrix<double, 6, kArmDof> jstar = Eigen::Matrix<double, 6, kArmDof>::Zero();
  Eigen::Matrix<double, 6, 1> drift = Eigen::Matrix<double, 6, 1>::Zero();
};

// H of Eq. (1) factored by its arrow structure: what a solve needs of H alone, so that several
// right-hand sides at one state share it (the integrator's end-of-interval evaluation and its
// restart at the communication point, which differ in the inputs only).
struct MassMatrixFactor {
  std::array<Eigen::Matrix3d, kArms> arm_inverse{};   // H_k^-1
  std::array<Eigen::Matrix3d, kArms> arm_coupling{};  // H_k^-1 H_bk^T
  Eigen::Matrix3d schur_inverse = Eigen::Matrix3d::Identity();  // (H_b - sum_k H_bk H_k^-1 H_bk^T)^-1
};

class RobotModel {
 public:
  explicit RobotModel(const PlantParameters& params);  // validates, throws std::invalid_argument

  const PlantParameters& parameters() const { return params_; }

  void evaluate(const RobotVector& q, const RobotVector& qdot, RobotKinematics& out) const;
  // What generalized_jacobian() and a controller read, bit for bit as evaluate() gives them: the
  // tips (pose, twist, jacobian) and the base rows of H (rows 0-2, with the top-left 3x3 block
  // symmetric). The arm rows of H, c, the tips' bias accelerations, the joints and the base
  // corners are left as they were: no centripetal terms are computed.
  void evaluate_control(const RobotVector& q, const RobotVector& qdot, RobotKinematics& out) const;

  // Eq. (1) solved for the robot accelerations: each arm block of H eliminated onto the base
  // (Schur complement, closed-form 3x3 inverses; robot_model.cpp). With a factor of kin's H,
  // the solve alone; the same bits either way.
  MassMatrixFactor factor_mass_matrix(const RobotKinematics& kin) const;
  RobotVector forward_dynamics(const RobotKinematics& kin, const JointVector& joint_torque,
                               const std::array<Wrench2, kArms>& tip_wrench) const;
  RobotVector forward_dynamics(const RobotKinematics& kin, const MassMatrixFactor& factor,
                               const JointVector& joint_torque,
                               const std::array<Wrench2, kArms>& tip_wrench) const;

  // Summed over the bodies from their own velocities (not from H): linear, and angular about
  // the inertial origin.
  Momentum momentum(const RobotVector& q, const RobotVector& qdot) const;
  double kinetic_energy(const RobotKinematics& kin, const RobotVector& qdot) const;
  GeneralizedJacobian generalized_jacobian(const RobotKinematics& kin, const RobotVector& qdot) const;

 private:
  PlantParameters params_;
};

// Target disc: free rigid body under the contact wrench.
Eigen::Vector3d target_acceleration(const TargetParameters& target, const Wrench2& wrench);
Momentum target_momentum(const TargetParameters& target, const BodyState2& state);
double target_kinetic_energy(const TargetParameters& target, const BodyState2& state);

}  // namespace dualcap::plant
