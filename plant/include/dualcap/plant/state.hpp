// Generalized coordinates of the robot + target system.
#pragma once

#include <Eigen/Core>

#include "dualcap/plant/parameters.hpp"
#include "dualcap/planar.hpp"

namespace dualcap::plant {

// Robot: base (x, y, theta) then arm 1 joints (phi1_1..3) then arm 2 joints (phi2_1..3).
inline constexpr int kRobotDof = 3 + kArms * kLinksPerArm;  // 9
inline constexpr int kArmDof = kArms * kLinksPerArm;        // 6
// Whole plant: robot then target (x, y, theta).
inline constexpr int kPlantDof = kRobotDof + 3;  // 12

using RobotVector = Eigen::Matrix<double, kRobotDof, 1>;
using RobotMatrix = Eigen::Matrix<double, kRobotDof, kRobotDof>;
using JointVector = Eigen::Matrix<double, kArmDof, 1>;
using PlantVector = Eigen::Matrix<double, kPlantDof, 1>;

namespace index {
inline constexpr int base_x = 0;
inline constexpr int base_y = 1;
inline constexpr int base_theta = 2;
inline constexpr int arm1 = 3;  // first joint of arm 1
inline constexpr int arm2 = 6;  // first joint of arm 2
inline constexpr int target_x = 9;
inline constexpr int target_y = 10;
inline constexpr int target_theta = 11;
inline constexpr int arm(int k) { return arm1 + kLinksPerArm * k; }
}  // namespace index

struct PlantState {
  PlantVector q = PlantVector::Zero();
  PlantVector qdot = PlantVector::Zero();

  auto robot_q() const { return q.head<kRobotDof>(); }
  auto robot_qdot() const { return qdot.head<kRobotDof>(); }
  BodyState2 target() const {
    return {{q[index::target_x], q[index::target_y]}, q[index::target_theta],
            {qdot[index::target_x], qdot[index::target_y]}, qdot[index::target_theta]};
  }
};

// The whole state at t = 0, defaults = Table 2 (docs/MODEL.md §2): base at the origin at rest,
// joint angles phi1 = [78 -90 -78] deg, phi2 = [-78 90 78] deg, target at the midpoint between
// the tips, at rest, spinning at omega_t = 3 rad/s.
//
// Two ways to give the robot's rates, never both:
//  - approach_speed = V_h != 0 (our choice for the paper's runs, docs/MODEL.md §2): joint and base
//    rates that give hand 1 (+V_h, 0) and hand 2 (-V_h, 0) with zero hand rotation and zero total
//    robot momentum (J* phidot = xdot_h, drift = 0). The explicit rates must then be 0.
//  - approach_speed = 0: base_rate and joint_rates as given (zero: the robot at rest).
// The target's position is the midpoint between the two tip-sphere centres at the given robot
// pose plus target_offset, so it follows the geometry and the pose (Sec. 5.2: both hands on a
// line through the target's centre of mass).
// The default reading's start (docs/MODEL.md §2, "The start"): the target 10 mm from the midpoint
// towards hand 2. Sec. 4.2 (1) has both hands close in "until either hand contacts the target" and
// the impacts then alternate; with the target exactly midway both hands touch in the same step.
// When hand 2 touches, hand 1 is 2 dx further from the target, and the rate servo stops its arm
// over about V_h tau = 14 mm at 0.3 m/s (tau = 46 ms, the servo's slowest time constant): 2 dx
// must exceed that at every V_h of the grid, so dx >= 7 mm; 10 mm keeps a margin for the lag of
// the stop. Table 2's midpoint is an offset of 0.
inline constexpr double kReadingTargetOffsetX = 0.01;  // m

struct InitialConditions {
  Eigen::Vector3d base_pose = Eigen::Vector3d::Zero();  // x, y (m), theta (rad)
  Eigen::Vector3d base_rate = Eigen::Vector3d::Zero();  // vx, vy (m/s), omega (rad/s)
  JointVector joint_angles = table2_joint_angles();     // rad, arm 1 then arm 2
  JointVector joint_rates = JointVector::Zero();        // rad/s
  Vec2 target_offset = Vec2::Zero();                    // m, from the midpoint between the tips
  double target_angle = 0.0;                            // rad
  Vec2 target_velocity = Vec2::Zero();                  // m/s
  double target_spin = 3.0;                             // omega_t, rad/s
  double approach_speed = 0.0;                          // V_h, m/s (see above)

  static JointVector table2_joint_angles();
  // Throws dualcap::FieldError naming the field as the plant FMU does ("init.arm1.q[2]",
  // "init.base.vx", "init.target.omega", "init.approach_speed"): every value finite, and the
  // explicit rates 0 while approach_speed is not.
  void validate() const;
};

// The state these conditions give (validates them and the parameters; FieldError "init.
// approach_speed" when J* is singular at the given pose, so no rates give the approach).
PlantState initial_state(const PlantParameters& params, const InitialConditions& init);

// Table 2 with the given spin and approach speed (the paper's runs; tests).
PlantState paper_initial_state(const PlantParameters& params, double target_spin = 3.0,
                               double approach_speed = 0.0);

// External inputs held constant over an integration interval.
struct PlantInputs {
  JointVector joint_torque = JointVector::Zero();  // N m, arm 1 joints then arm 2 joints
  std::array<Wrench2, kArms> tip_wrench{};         // on each tip, moment about the tip-sphere centre
  Wrench2 target_wrench{};                         // on the target, moment about its centre of mass
};

}  // namespace dualcap::plant
