// Internal: RobotModel::evaluate in its two halves, for the integrator. Every right-hand side
// needs H, c and the tip jacobians (Eq. 1); only the state at a communication point needs the
// rest (tip poses and twists, bias accelerations, joints, base corners), which is computed from
// the same chain when it is asked for. Together they give evaluate()'s bits.
#pragma once

#include "chain.hpp"
#include "dualcap/plant/robot_model.hpp"

namespace dualcap::plant::detail {

// H (all of it), c and the tip jacobians at (q, qdot); the chain is kept for the completion.
// The other members of out are left as they were.
void evaluate_dynamics(const PlantParameters& params, const RobotVector& q,
                       const RobotVector& qdot, Chain& chain, RobotKinematics& out);

// The rest of out from the chain and the jacobians evaluate_dynamics gave at the same qdot.
void complete_kinematics(const PlantParameters& params, const Chain& chain,
                         const RobotVector& qdot, RobotKinematics& out);

}  // namespace dualcap::plant::detail
