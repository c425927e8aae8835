#include "dualcap/plant/state.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/LU>

#include "dualcap/plant/robot_model.hpp"
#include "field_error.hpp"

namespace dualcap::plant {
namespace {

constexpr double deg(double degrees) { return degrees * std::numbers::pi / 180.0; }

void require_finite(const char* field, double value) {
  if (!std::isfinite(value)) detail::reject_field(field, "finite", value);
}

}  // namespace

PlantState paper_initial_state(const PlantParameters& params, double target_spin,
                               double approach_speed) {
  require_finite("target_spin", target_spin);
  require_finite("approach_speed", approach_speed);
  const RobotModel model(params);  // validates params

  // Table 2.
  PlantState state;
  state.q.segment<3>(index::arm1) << deg(78), deg(-90), deg(-78);
  state.q.segment<3>(index::arm2) << deg(-78), deg(90), deg(78);

  RobotKinematics kin;
  model.evaluate(state.q.head<kRobotDof>(), RobotVector::Zero(), kin);
  // Sec. 5.2: both hands on a line through the target's centre of mass.
  const Vec2 target = 0.5 * (kin.tips[0].pose_twist.position + kin.tips[1].pose_twist.position);
  state.q[index::target_x] = target.x();
  state.q[index::target_y] = target.y();
  state.qdot[index::target_theta] = target_spin;

  if (approach_speed != 0.0) {
    // Approach phase already under way (NOTES.md §2, our choice): with zero robot momentum the
    // drift vanishes, so J* phidot = xdot_h; the base moves as momentum conservation demands.
    const GeneralizedJacobian g = model.generalized_jacobian(kin, RobotVector::Zero());
    Eigen::Matrix<double, 6, 1> hand_twist;
    hand_twist << approach_speed, 0.0, 0.0, -approach_speed, 0.0, 0.0;
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, kArmDof>> lu(g.jstar);
    if (!lu.isInvertible()) throw std::invalid_argument("paper_initial_state: J* is singular");
    const JointVector joint_rate = lu.solve(hand_twist);
    const Eigen::Matrix3d hb = kin.mass_matrix.topLeftCorner<3, 3>();
    const Eigen::Vector3d base_rate =
        -hb.inverse() * (kin.mass_matrix.topRightCorner<3, kArmDof>() * joint_rate);
    state.qdot.head<3>() = base_rate;
    state.qdot.segment<kArmDof>(index::arm1) = joint_rate;
  }
  return state;
}

}  // namespace dualcap::plant
