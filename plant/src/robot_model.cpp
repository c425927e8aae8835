#include "dualcap/plant/robot_model.hpp"

#include <array>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "chain.hpp"

namespace dualcap::plant {
namespace {

using detail::Chain;
using detail::ChainPoint;

double body_mass(const PlantParameters& p, int body) {
  if (body == 0) return p.base.mass;
  return p.arms[(body - 1) / kLinksPerArm].links[(body - 1) % kLinksPerArm].mass;
}

double body_inertia(const PlantParameters& p, int body) {
  if (body == 0) return p.base.inertia;
  return p.arms[(body - 1) / kLinksPerArm].links[(body - 1) % kLinksPerArm].inertia;
}

}  // namespace

RobotModel::RobotModel(const PlantParameters& params) : params_(params) { params_.validate(); }

void RobotModel::evaluate(const RobotVector& q, const RobotVector& qdot,
                          RobotKinematics& out) const {
  Chain chain;
  detail::evaluate_chain(params_, q, qdot, chain);

  // Eq. (1): H = sum m Jv^T Jv + I Jw^T Jw. The velocity terms are the generalized forces of the
  // bias accelerations, c = sum m Jv^T (Jdot_v qdot); planar bodies have no gyroscopic moment.
  out.mass_matrix.setZero();
  out.velocity_terms.setZero();
  // The base itself: Jv = [I2 0], Jw = e_theta, no bias acceleration.
  out.mass_matrix(index::base_x, index::base_x) = params_.base.mass;
  out.mass_matrix(index::base_y, index::base_y) = params_.base.mass;
  out.mass_matrix(index::base_theta, index::base_theta) = params_.base.inertia;
  for (int k = 0; k < kArms; ++k) {
    // A link moves with the base and its own arm only: accumulate on those six coordinates.
    Eigen::Matrix<double, 6, 6> block = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> bias_force = Eigen::Matrix<double, 6, 1>::Zero();
    for (int j = 0; j < kLinksPerArm; ++j) {
      const ChainPoint& com = chain.body_com[detail::body_index(k, j)];
      const LinkParameters& link = params_.arms[k].links[j];
      Eigen::Matrix<double, 2, 6> jv;
      jv << com.jv.leftCols<3>(), com.jv.middleCols<3>(index::arm(k));
      Eigen::Matrix<double, 1, 6> jw;
      jw << com.jw.leftCols<3>(), com.jw.middleCols<3>(index::arm(k));
      block.noalias() += link.mass * jv.transpose().lazyProduct(jv);
      block.noalias() += link.inertia * jw.transpose().lazyProduct(jw);
      bias_force.noalias() += link.mass * jv.transpose() * com.bias;
    }
    const int a = index::arm(k);
    out.mass_matrix.topLeftCorner<3, 3>() += block.topLeftCorner<3, 3>();
    out.mass_matrix.block<3, 3>(0, a) += block.topRightCorner<3, 3>();
    out.mass_matrix.block<3, 3>(a, 0) += block.bottomLeftCorner<3, 3>();
    out.mass_matrix.block<3, 3>(a, a) += block.bottomRightCorner<3, 3>();
    out.velocity_terms.head<3>() += bias_force.head<3>();
    out.velocity_terms.segment<3>(a) += bias_force.tail<3>();
  }

  for (int k = 0; k < kArms; ++k) {
    const ChainPoint& tip = chain.joints[k][kLinksPerArm];
    TipKinematics& t = out.tips[k];
    t.pose_twist.position = tip.position;
    t.pose_twist.angle = tip.angle;
    t.pose_twist.velocity = tip.jv * qdot;
    t.pose_twist.angular_velocity = chain.tip_rate[k];
    t.jacobian.topRows<2>() = tip.jv;
    t.jacobian.row(2) = tip.jw;
    t.bias_acceleration << tip.bias, 0.0;
    for (int i = 0; i <= kLinksPerArm; ++i) out.joints[k][i] = chain.joints[k][i].position;
  }

  const Vec2 base = q.head<2>();
  const double c = std::cos(q[index::base_theta]);
  const double s = std::sin(q[index::base_theta]);
  const double hw = 0.5 * params_.base.width;
  const double hd = 0.5 * params_.base.depth;
  const std::array<Vec2, 4> corners{Vec2{-hw, -hd}, Vec2{hw, -hd}, Vec2{hw, hd}, Vec2{-hw, hd}};
  for (int i = 0; i < 4; ++i) {
    out.base_corners[i] = base + Vec2{c * corners[i].x() - s * corners[i].y(),
                                      s * corners[i].x() + c * corners[i].y()};
  }
}

RobotVector RobotModel::forward_dynamics(const RobotKinematics& kin,
                                         const JointVector& joint_torque,
                                         const std::array<Wrench2, kArms>& tip_wrench) const {
  // Eq. (1) with the errata of NOTES.md §1.1: H qddot + c = [0; tau] + sum_k J_tip^kT [f; n].
  RobotVector generalized_force = RobotVector::Zero();
  generalized_force.tail<kArmDof>() = joint_torque;
  for (int k = 0; k < kArms; ++k) {
    const Eigen::Vector3d wrench{tip_wrench[k].force.x(), tip_wrench[k].force.y(),
                                 tip_wrench[k].moment};
    generalized_force.noalias() += kin.tips[k].jacobian.transpose() * wrench;
  }
  const RobotVector rhs = generalized_force - kin.velocity_terms;

  // H is an arrow (evaluate(): a link moves with the base and its own arm only),
  //   H = [H_b H_b1 H_b2; H_b1^T H_1 0; H_b2^T 0 H_2],
  // so each arm's 3x3 block is eliminated onto the base (Schur complement): three closed-form
  // 3x3 inverses (the blocks are symmetric positive definite and well scaled: kg m^2) instead
  // of one pivoting 9x9 LDLT, no fill-in, no allocation.
  const RobotMatrix& h = kin.mass_matrix;
  Eigen::Matrix3d schur = h.topLeftCorner<3, 3>();
  Eigen::Vector3d base_rhs = rhs.head<3>();
  std::array<Eigen::Matrix3d, kArms> arm_coupling;  // H_k^-1 H_bk^T
  std::array<Eigen::Vector3d, kArms> arm_free;      // H_k^-1 rhs_k
  for (int k = 0; k < kArms; ++k) {
    const int a = index::arm(k);
    const Eigen::Matrix3d arm_inverse = h.block<3, 3>(a, a).inverse();
    arm_coupling[k].noalias() = arm_inverse * h.block<3, 3>(a, 0);
    arm_free[k].noalias() = arm_inverse * rhs.segment<3>(a);
    schur.noalias() -= h.block<3, 3>(0, a) * arm_coupling[k];
    base_rhs.noalias() -= h.block<3, 3>(0, a) * arm_free[k];
  }
  RobotVector qddot;
  qddot.head<3>().noalias() = schur.inverse() * base_rhs;
  for (int k = 0; k < kArms; ++k) {
    qddot.segment<3>(index::arm(k)) = arm_free[k] - arm_coupling[k] * qddot.head<3>();
  }
  return qddot;
}

Momentum RobotModel::momentum(const RobotVector& q, const RobotVector& qdot) const {
  Chain chain;
  detail::evaluate_chain(params_, q, qdot, chain);
  Momentum total;
  for (int b = 0; b < detail::kBodies; ++b) {
    const ChainPoint& com = chain.body_com[b];
    const double m = body_mass(params_, b);
    const Vec2 v = com.jv * qdot;
    total.linear += m * v;
    total.angular += m * cross(com.position, v) + body_inertia(params_, b) * com.jw.dot(qdot);
  }
  return total;
}

double RobotModel::kinetic_energy(const RobotKinematics& kin, const RobotVector& qdot) const {
  return 0.5 * qdot.dot(kin.mass_matrix * qdot);
}

GeneralizedJacobian RobotModel::generalized_jacobian(const RobotKinematics& kin,
                                                     const RobotVector& qdot) const {
  Eigen::Matrix<double, 6, 3> jb;
  Eigen::Matrix<double, 6, kArmDof> jm;
  for (int k = 0; k < kArms; ++k) {
    jb.middleRows<3>(3 * k) = kin.tips[k].jacobian.leftCols<3>();
    jm.middleRows<3>(3 * k) = kin.tips[k].jacobian.rightCols<kArmDof>();
  }
  const Eigen::Matrix3d hb = kin.mass_matrix.topLeftCorner<3, 3>();
  const Eigen::Matrix<double, 3, kArmDof> hbm = kin.mass_matrix.topRightCorner<3, kArmDof>();
  // M_b = H_b xdot_b + H_bm phidot: the base rows of H qdot (linear momentum and angular
  // momentum about the base centre of mass), constant without external forces.
  const Eigen::Vector3d base_momentum = kin.mass_matrix.topRows<3>() * qdot;
  const Eigen::LDLT<Eigen::Matrix3d> hb_factor(hb);

  GeneralizedJacobian g;
  g.jstar = jm - jb * hb_factor.solve(hbm);
  g.drift = jb * hb_factor.solve(base_momentum);
  return g;
}

Eigen::Vector3d target_acceleration(const TargetParameters& target, const Wrench2& wrench) {
  return {wrench.force.x() / target.mass, wrench.force.y() / target.mass,
          wrench.moment / target.inertia};
}

Momentum target_momentum(const TargetParameters& target, const BodyState2& state) {
  return {target.mass * state.velocity, target.mass * cross(state.position, state.velocity) +
                                            target.inertia * state.angular_velocity};
}

double target_kinetic_energy(const TargetParameters& target, const BodyState2& state) {
  return 0.5 * target.mass * state.velocity.squaredNorm() +
         0.5 * target.inertia * state.angular_velocity * state.angular_velocity;
}

}  // namespace dualcap::plant
