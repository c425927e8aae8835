#include "dualcap/plant/state.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/LU>

#include "dualcap/plant/robot_model.hpp"
#include "dualcap/field_checks.hpp"

namespace dualcap::plant {
namespace {

using checks::require_finite;

constexpr double deg(double degrees) { return degrees * std::numbers::pi / 180.0; }

std::string arm_field(int k, const char* what, int j) {
  return "init.arm" + std::to_string(k + 1) + "." + what + "[" + std::to_string(j + 1) + "]";
}

}  // namespace

JointVector InitialConditions::table2_joint_angles() {
  JointVector q;
  q << deg(78), deg(-90), deg(-78), deg(-78), deg(90), deg(78);
  return q;
}

void InitialConditions::validate() const {
  static constexpr const char* kBasePose[] = {"init.base.x", "init.base.y", "init.base.theta"};
  static constexpr const char* kBaseRate[] = {"init.base.vx", "init.base.vy", "init.base.omega"};
  for (int i = 0; i < 3; ++i) {
    require_finite(kBasePose[i], base_pose[i]);
    require_finite(kBaseRate[i], base_rate[i]);
  }
  for (int k = 0; k < kArms; ++k) {
    for (int j = 0; j < kLinksPerArm; ++j) {
      require_finite(arm_field(k, "q", j), joint_angles[kLinksPerArm * k + j]);
      require_finite(arm_field(k, "qd", j), joint_rates[kLinksPerArm * k + j]);
    }
  }
  require_finite("init.target.dx", target_offset.x());
  require_finite("init.target.dy", target_offset.y());
  require_finite("init.target.theta", target_angle);
  require_finite("init.target.vx", target_velocity.x());
  require_finite("init.target.vy", target_velocity.y());
  require_finite("init.target.omega", target_spin);
  require_finite("init.approach_speed", approach_speed);
  if (approach_speed == 0.0) return;
  // V_h derives the robot's rates: an explicit one as well would be silently overridden.
  constexpr const char* kDerived = "0 while init.approach_speed is not 0 (it derives the rates)";
  for (int i = 0; i < 3; ++i) {
    if (base_rate[i] != 0.0) checks::reject(kBaseRate[i], kDerived, base_rate[i]);
  }
  for (int k = 0; k < kArms; ++k) {
    for (int j = 0; j < kLinksPerArm; ++j) {
      const double rate = joint_rates[kLinksPerArm * k + j];
      if (rate != 0.0) checks::reject(arm_field(k, "qd", j), kDerived, rate);
    }
  }
}

PlantState initial_state(const PlantParameters& params, const InitialConditions& init) {
  init.validate();
  const RobotModel model(params);  // validates params

  PlantState state;
  state.q.head<3>() = init.base_pose;
  state.q.segment<kArmDof>(index::arm1) = init.joint_angles;
  state.qdot.head<3>() = init.base_rate;
  state.qdot.segment<kArmDof>(index::arm1) = init.joint_rates;

  RobotKinematics kin;
  model.evaluate(state.q.head<kRobotDof>(), RobotVector::Zero(), kin);
  // Sec. 5.2: both hands on a line through the target's centre of mass.
  const Vec2 target = 0.5 * (kin.tips[0].pose_twist.position + kin.tips[1].pose_twist.position) +
                      init.target_offset;
  state.q[index::target_x] = target.x();
  state.q[index::target_y] = target.y();
  state.q[index::target_theta] = init.target_angle;
  state.qdot[index::target_x] = init.target_velocity.x();
  state.qdot[index::target_y] = init.target_velocity.y();
  state.qdot[index::target_theta] = init.target_spin;

  if (init.approach_speed != 0.0) {
    // Approach phase already under way (docs/MODEL.md §2, our choice): with zero robot momentum the
    // drift vanishes, so J* phidot = xdot_h; the base moves as momentum conservation demands.
    const GeneralizedJacobian g = model.generalized_jacobian(kin, RobotVector::Zero());
    Eigen::Matrix<double, 6, 1> hand_twist;
    hand_twist << init.approach_speed, 0.0, 0.0, -init.approach_speed, 0.0, 0.0;
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, kArmDof>> lu(g.jstar);
    if (!lu.isInvertible()) {
      checks::reject("init.approach_speed", "0 where J* is singular (at the given joint angles)",
                           init.approach_speed);
    }
    const JointVector joint_rate = lu.solve(hand_twist);
    const Eigen::Matrix3d hb = kin.mass_matrix.topLeftCorner<3, 3>();
    const Eigen::Vector3d base_rate =
        -hb.inverse() * (kin.mass_matrix.topRightCorner<3, kArmDof>() * joint_rate);
    state.qdot.head<3>() = base_rate;
    state.qdot.segment<kArmDof>(index::arm1) = joint_rate;
  }
  return state;
}

PlantState paper_initial_state(const PlantParameters& params, double target_spin,
                               double approach_speed) {
  InitialConditions init;
  init.target_spin = target_spin;
  init.approach_speed = approach_speed;
  return initial_state(params, init);
}

}  // namespace dualcap::plant
