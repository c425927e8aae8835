#include "dualcap/plant/robot_model.hpp"

#include <array>
#include <cmath>

#include <Eigen/LU>

#include "chain.hpp"
#include "model_evaluation.hpp"

namespace dualcap::plant {
using detail::ArmChain;
using detail::Chain;

namespace {

// Link `link_index` of arm k into the upper triangle of H and into c (the sums of evaluate()).
// A template so that the loops over the coordinates moving the link have fixed lengths. Without
// `full`, only the base rows of H (x, y, theta; the terms with a = 0 below) and no c: the
// generalized Jacobian's inputs, each entry summed from the same terms in the same order.
template <int link_index, bool full>
void add_link(const Chain& chain, int k, const LinkParameters& link, RobotMatrix& h,
              RobotVector& c) {
  constexpr int moving = link_index + 2;  // theta, then joints 1 .. link_index + 1 of the arm
  const ArmChain& arm = chain.arms[k];
  const double m = link.mass;
  const Vec2& p = arm.com[link_index];
  const Vec2& bias = arm.com_bias[link_index];
  std::array<int, moving> coordinate{};
  std::array<Vec2, moving> lever{};
  coordinate[0] = index::base_theta;
  lever[0] = p - chain.base;
  for (int i = 0; i + 1 < moving; ++i) {
    coordinate[i + 1] = index::arm(k) + i;
    lever[i + 1] = p - arm.joint[i];
  }
  h(index::base_x, index::base_x) += m;
  h(index::base_y, index::base_y) += m;
  if constexpr (full) {
    c[index::base_x] += m * bias.x();
    c[index::base_y] += m * bias.y();
  }
  for (int a = 0; a < moving; ++a) {
    const int ca = coordinate[a];
    h(index::base_x, ca) -= m * lever[a].y();
    h(index::base_y, ca) += m * lever[a].x();
    if constexpr (full) {
      c[ca] += m * cross(lever[a], bias);
    } else if (a > 0) {
      continue;  // rows of the arm joints
    }
    for (int b = a; b < moving; ++b) h(ca, coordinate[b]) += m * lever[a].dot(lever[b]) + link.inertia;
  }
}

// Tip k's jacobian: v = xdot_b + perp(p - p_b) thetadot + sum_i perp(p - p_i) phidot_i (chain.hpp).
void fill_tip_jacobian(const Chain& chain, int k, TipJacobian& jacobian) {
  const ArmChain& arm = chain.arms[k];
  const Vec2& tip = arm.joint[kLinksPerArm];
  jacobian.setZero();
  jacobian(0, index::base_x) = 1.0;
  jacobian(1, index::base_y) = 1.0;
  jacobian.block<2, 1>(0, index::base_theta) = perp(tip - chain.base);
  jacobian(2, index::base_theta) = 1.0;
  for (int i = 0; i < kLinksPerArm; ++i) {
    jacobian.block<2, 1>(0, index::arm(k) + i) = perp(tip - arm.joint[i]);
    jacobian(2, index::arm(k) + i) = 1.0;
  }
}

// Tip k's pose and twist, from its jacobian.
void fill_tip_pose(const Chain& chain, int k, const RobotVector& qdot, TipKinematics& t) {
  const ArmChain& arm = chain.arms[k];
  t.pose_twist.position = arm.joint[kLinksPerArm];
  t.pose_twist.angle = arm.angle[kLinksPerArm - 1];
  t.pose_twist.velocity = t.jacobian.topRows<2>() * qdot;
  t.pose_twist.angular_velocity = arm.rate[kLinksPerArm - 1];
}

// What the dynamics and the controller's evaluation share: the chain, the base rows of H (all
// of H and c with `full`, the dynamics) and the tip jacobians.
template <bool full>
void evaluate_model(const PlantParameters& params, const RobotVector& q, const RobotVector& qdot,
                    detail::Chain& chain, RobotKinematics& out) {
  detail::evaluate_chain<full>(params, q, qdot, chain);

  // Eq. (1): H = sum m Jv^T Jv + I Jw^T Jw. The velocity terms are the generalized forces of the
  // bias accelerations, c = sum m Jv^T (Jdot_v qdot); planar bodies have no gyroscopic moment.
  // With the point jacobian of chain.hpp, a body at p with lever arms r_a = p - o_a to the
  // origins of the rotational coordinates that move it (theta: p_b, phi_i: p_i) adds
  //   H(x,x) = H(y,y) += m,  H(x,a) += -m r_a.y,  H(y,a) += m r_a.x,  H(a,b) += m r_a.r_b + I,
  //   c_x += m bias.x,  c_y += m bias.y,  c_a += m cross(r_a, bias):
  // only the nonzero products of the full 2x9 jacobians. A link moves with the base and its own
  // arm only, which gives H its arrow structure (forward_dynamics relies on it).
  RobotMatrix& h = out.mass_matrix;
  RobotVector& c = out.velocity_terms;
  if constexpr (full) {
    h.triangularView<Eigen::Upper>().setZero();  // the mirror below writes the rest
    c.setZero();
  } else {
    h.topRows<3>().setZero();
  }
  h(index::base_x, index::base_x) = params.base.mass;  // the base itself: Jv = [I2 0], Jw = e_theta
  h(index::base_y, index::base_y) = params.base.mass;
  h(index::base_theta, index::base_theta) = params.base.inertia;
  for (int k = 0; k < kArms; ++k) {
    add_link<0, full>(chain, k, params.arms[k].links[0], h, c);
    add_link<1, full>(chain, k, params.arms[k].links[1], h, c);
    add_link<2, full>(chain, k, params.arms[k].links[2], h, c);
  }
  // Only the upper triangle was accumulated (coordinates ascend): mirror it, exactly symmetric.
  constexpr int mirrored = full ? kRobotDof : 3;
  for (int col = 0; col < mirrored; ++col) {
    for (int row = col + 1; row < mirrored; ++row) h(row, col) = h(col, row);
  }
  for (int k = 0; k < kArms; ++k) fill_tip_jacobian(chain, k, out.tips[k].jacobian);
}

}  // namespace

namespace detail {

void evaluate_dynamics(const PlantParameters& params, const RobotVector& q,
                       const RobotVector& qdot, Chain& chain, RobotKinematics& out) {
  evaluate_model<true>(params, q, qdot, chain, out);
}

void complete_kinematics(const PlantParameters& params, const Chain& chain,
                         const RobotVector& qdot, RobotKinematics& out) {
  for (int k = 0; k < kArms; ++k) {
    const ArmChain& arm = chain.arms[k];
    fill_tip_pose(chain, k, qdot, out.tips[k]);
    out.tips[k].bias_acceleration << arm.joint_bias[kLinksPerArm], 0.0;
    out.joints[k] = arm.joint;
  }
  const double cs = chain.cos_theta;
  const double sn = chain.sin_theta;
  const double hw = 0.5 * params.base.width;
  const double hd = 0.5 * params.base.depth;
  const std::array<Vec2, 4> corners{Vec2{-hw, -hd}, Vec2{hw, -hd}, Vec2{hw, hd}, Vec2{-hw, hd}};
  for (int i = 0; i < 4; ++i) {
    out.base_corners[i] = chain.base + Vec2{cs * corners[i].x() - sn * corners[i].y(),
                                            sn * corners[i].x() + cs * corners[i].y()};
  }
}

}  // namespace detail

RobotModel::RobotModel(const PlantParameters& params) : params_(params) { params_.validate(); }

void RobotModel::evaluate(const RobotVector& q, const RobotVector& qdot,
                          RobotKinematics& out) const {
  Chain chain;
  detail::evaluate_dynamics(params_, q, qdot, chain, out);
  detail::complete_kinematics(params_, chain, qdot, out);
}

void RobotModel::evaluate_control(const RobotVector& q, const RobotVector& qdot,
                                  RobotKinematics& out) const {
  Chain chain;
  evaluate_model<false>(params_, q, qdot, chain, out);
  for (int k = 0; k < kArms; ++k) fill_tip_pose(chain, k, qdot, out.tips[k]);
}

MassMatrixFactor RobotModel::factor_mass_matrix(const RobotKinematics& kin) const {
  // H of Eq. (1) is an arrow (evaluate(): a link moves with the base and its own arm only),
  //   H = [H_b H_b1 H_b2; H_b1^T H_1 0; H_b2^T 0 H_2],
  // so each arm's 3x3 block is eliminated onto the base (Schur complement): three closed-form
  // 3x3 inverses (the blocks are symmetric positive definite and well scaled: kg m^2) instead
  // of one pivoting 9x9 LDLT, no fill-in, no allocation.
  const RobotMatrix& h = kin.mass_matrix;
  MassMatrixFactor f;
  Eigen::Matrix3d schur = h.topLeftCorner<3, 3>();
  for (int k = 0; k < kArms; ++k) {
    const int a = index::arm(k);
    f.arm_inverse[k] = h.block<3, 3>(a, a).inverse();
    f.arm_coupling[k].noalias() = f.arm_inverse[k] * h.block<3, 3>(a, 0);
    schur.noalias() -= h.block<3, 3>(0, a) * f.arm_coupling[k];
  }
  f.schur_inverse = schur.inverse();
  return f;
}

RobotVector RobotModel::forward_dynamics(const RobotKinematics& kin,
                                         const JointVector& joint_torque,
                                         const std::array<Wrench2, kArms>& tip_wrench) const {
  return forward_dynamics(kin, factor_mass_matrix(kin), joint_torque, tip_wrench);
}

RobotVector RobotModel::forward_dynamics(const RobotKinematics& kin, const MassMatrixFactor& f,
                                         const JointVector& joint_torque,
                                         const std::array<Wrench2, kArms>& tip_wrench) const {
  // Eq. (1) with the errata of docs/MODEL.md §1.1: H qddot + c = [0; tau] + sum_k J_tip^kT [f; n].
  RobotVector generalized_force = RobotVector::Zero();
  generalized_force.tail<kArmDof>() = joint_torque;
  for (int k = 0; k < kArms; ++k) {
    const Eigen::Vector3d wrench{tip_wrench[k].force.x(), tip_wrench[k].force.y(),
                                 tip_wrench[k].moment};
    generalized_force.noalias() += kin.tips[k].jacobian.transpose() * wrench;
  }
  const RobotVector rhs = generalized_force - kin.velocity_terms;

  // The factor's elimination applied to rhs: the base first, then each arm.
  const RobotMatrix& h = kin.mass_matrix;
  Eigen::Vector3d base_rhs = rhs.head<3>();
  std::array<Eigen::Vector3d, kArms> arm_free;  // H_k^-1 rhs_k
  for (int k = 0; k < kArms; ++k) {
    const int a = index::arm(k);
    arm_free[k].noalias() = f.arm_inverse[k] * rhs.segment<3>(a);
    base_rhs.noalias() -= h.block<3, 3>(0, a) * arm_free[k];
  }
  RobotVector qddot;
  qddot.head<3>().noalias() = f.schur_inverse * base_rhs;
  for (int k = 0; k < kArms; ++k) {
    qddot.segment<3>(index::arm(k)) = arm_free[k] - f.arm_coupling[k] * qddot.head<3>();
  }
  return qddot;
}

Momentum RobotModel::momentum(const RobotVector& q, const RobotVector& qdot) const {
  Chain chain;
  detail::evaluate_chain(params_, q, qdot, chain);
  Momentum total;
  const Vec2 base_velocity = qdot.head<2>();
  total.linear += params_.base.mass * base_velocity;
  total.angular += params_.base.mass * cross(chain.base, base_velocity) +
                   params_.base.inertia * qdot[index::base_theta];
  for (int k = 0; k < kArms; ++k) {
    const ArmChain& arm = chain.arms[k];
    for (int j = 0; j < kLinksPerArm; ++j) {
      const LinkParameters& link = params_.arms[k].links[j];
      const Vec2 v = detail::point_velocity(chain, qdot, k, j, arm.com[j]);
      total.linear += link.mass * v;
      total.angular += link.mass * cross(arm.com[j], v) + link.inertia * arm.rate[j];
    }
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
  // H_b is symmetric positive definite and well scaled (kg, kg m^2): a closed-form 3x3 inverse,
  // as in forward_dynamics. (An LDLT solve with a 3x6 right-hand side goes through Eigen's
  // blocked triangular solver, a third of the controller's step.)
  const Eigen::Matrix3d hb_inverse = hb.inverse();

  GeneralizedJacobian g;
  g.jstar.noalias() = jm - jb * (hb_inverse * hbm);
  g.drift.noalias() = jb * (hb_inverse * base_momentum);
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
