// Internal: positions, directions and bias accelerations of every point of the robot, the
// common ground of the mass matrix, the velocity terms, the tip jacobians and the momentum.
//
// The point jacobians are not stored: a point fixed on link j of arm k moves with
//   v = xdot_b + perp(p - p_b) thetadot + sum_{i<=j} perp(p - p_i) phidot_i,
// so its position and the joint positions p_i define its jacobian completely. Consumers use
// that structure directly (robot_model.cpp) instead of multiplying mostly-zero 2x9 blocks.
#pragma once

#include <array>

#include <Eigen/Core>

#include "dualcap/plant/parameters.hpp"
#include "dualcap/plant/state.hpp"

namespace dualcap::plant::detail {

// No default values: each of the four evaluations per communication step writes a chain (a
// fresh one, or the integrator's kept one), and evaluate_chain writes every member before
// anything reads it (the bias members only with `bias`; nothing reads them otherwise).
// Zero-filling them first cost 0.3 k instructions per step.
struct ArmChain {
  // Joints 1-3 (shoulder, elbow, wrist), then the tip-sphere centre.
  std::array<Vec2, kLinksPerArm + 1> joint;
  std::array<Vec2, kLinksPerArm + 1> joint_bias;  // Jdot_v qdot of each joint point
  std::array<Vec2, kLinksPerArm> com;             // link centres of mass
  std::array<Vec2, kLinksPerArm> com_bias;
  std::array<double, kLinksPerArm> angle;  // absolute direction of each link (not wrapped)
  std::array<double, kLinksPerArm> rate;  // its angular velocity; Jdot_w = 0 (angles linear in q)
};

struct Chain {
  Vec2 base = Vec2::Zero();
  double theta = 0.0;
  double cos_theta = 1.0;
  double sin_theta = 0.0;
  std::array<ArmChain, kArms> arms;
};

// Fills chain in place at (q, qdot); allocation free. Without `bias`, joint_bias and com_bias
// are left as they were: the controller's evaluation reads neither (robot_model.cpp).
template <bool bias = true>
void evaluate_chain(const PlantParameters& params, const RobotVector& q, const RobotVector& qdot,
                    Chain& chain);

// Velocity of point p fixed on link `link` of `arm` (link = -1: fixed on the base).
Vec2 point_velocity(const Chain& chain, const RobotVector& qdot, int arm, int link, const Vec2& p);

}  // namespace dualcap::plant::detail
