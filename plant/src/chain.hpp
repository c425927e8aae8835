// Internal: point kinematics of every rigid body of the robot, the common ground of the
// mass matrix, the velocity terms, the tip jacobians and the momentum.
#pragma once

#include <array>

#include <Eigen/Core>

#include "dualcap/plant/parameters.hpp"
#include "dualcap/plant/state.hpp"

namespace dualcap::plant::detail {

inline constexpr int kBodies = 1 + kArmDof;  // base, then arm 1 links 1-3, then arm 2 links 1-3

using PointJacobian = Eigen::Matrix<double, 2, kRobotDof>;
using AngleJacobian = Eigen::Matrix<double, 1, kRobotDof>;

// A point or a body frame of the chain: where it is, how it moves with qdot, and the part of
// its acceleration that does not come from qddot.
struct ChainPoint {
  Vec2 position = Vec2::Zero();
  double angle = 0.0;  // absolute direction of the body the point is fixed on
  PointJacobian jv = PointJacobian::Zero();
  AngleJacobian jw = AngleJacobian::Zero();
  Vec2 bias = Vec2::Zero();  // Jdot_v qdot; Jdot_w = 0 because every angle is linear in q
};

struct Chain {
  std::array<ChainPoint, kBodies> body_com{};  // centres of mass, body order as kBodies
  std::array<std::array<ChainPoint, kLinksPerArm + 1>, kArms> joints{};  // shoulder .. tip centre
  std::array<double, kArms> tip_rate{};  // angular velocity of link 3
};

inline constexpr int body_index(int arm, int link) { return 1 + kLinksPerArm * arm + link; }

// Fills chain in place at (q, qdot); allocation free.
void evaluate_chain(const PlantParameters& params, const RobotVector& q, const RobotVector& qdot,
                    Chain& chain);

}  // namespace dualcap::plant::detail
