#include "robot_fixtures.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

namespace dualcap::controller::testing {

plant::RobotVector table2_pose() {
  constexpr double deg = std::numbers::pi / 180.0;
  plant::RobotVector q = plant::RobotVector::Zero();
  q.segment<3>(plant::index::arm1) << 78.0 * deg, -90.0 * deg, -78.0 * deg;
  q.segment<3>(plant::index::arm2) << -78.0 * deg, 90.0 * deg, 78.0 * deg;
  return q;
}

plant::RobotVector rates_with_momentum(const plant::RobotModel& model, const plant::RobotVector& q,
                                       const plant::JointVector& joint_rates,
                                       const plant::Momentum& momentum) {
  const auto as_vector = [](const plant::Momentum& m) {
    return Eigen::Vector3d(m.linear.x(), m.linear.y(), m.angular);
  };
  plant::RobotVector qdot = plant::RobotVector::Zero();
  qdot.tail<plant::kArmDof>() = joint_rates;
  const Eigen::Vector3d from_joints = as_vector(model.momentum(q, qdot));
  Eigen::Matrix3d per_base_rate;
  for (int i = 0; i < 3; ++i) {
    plant::RobotVector unit = plant::RobotVector::Zero();
    unit[i] = 1.0;
    per_base_rate.col(i) = as_vector(model.momentum(q, unit));
  }
  qdot.head<3>() = per_base_rate.partialPivLu().solve(as_vector(momentum) - from_joints);
  return qdot;
}

Twist6 hand_twists_by_differences(const plant::RobotModel& model, const plant::RobotVector& q,
                                  const plant::RobotVector& qdot, double step) {
  plant::RobotKinematics plus, minus;
  model.evaluate(q + step * qdot, qdot, plus);
  model.evaluate(q - step * qdot, qdot, minus);
  Twist6 twist;
  for (std::size_t k = 0; k < 2; ++k) {
    const BodyState2& p = plus.tips[k].pose_twist;
    const BodyState2& m = minus.tips[k].pose_twist;
    const auto row = static_cast<Eigen::Index>(3 * k);
    twist.segment<2>(row) = (p.position - m.position) / (2.0 * step);
    // Arm 2's hand points along 180 deg: difference the angles modulo 2 pi.
    twist[row + 2] = std::remainder(p.angle - m.angle, 2.0 * std::numbers::pi) / (2.0 * step);
  }
  return twist;
}

Eigen::Matrix<double, plant::kArmDof, plant::kArmDof> generalized_inertia(
    const plant::RobotKinematics& kin) {
  const auto& h = kin.mass_matrix;
  const Eigen::Matrix3d h_b = h.topLeftCorner<3, 3>();
  const Eigen::Matrix<double, 3, plant::kArmDof> h_bm = h.topRightCorner<3, plant::kArmDof>();
  return h.bottomRightCorner<plant::kArmDof, plant::kArmDof>() -
         h_bm.transpose() * h_b.partialPivLu().solve(h_bm);
}

}  // namespace dualcap::controller::testing
