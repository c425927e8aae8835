#include "chain.hpp"

#include <cmath>
#include <numbers>

namespace dualcap::plant::detail {

template <bool bias>
void evaluate_chain(const PlantParameters& params, const RobotVector& q, const RobotVector& qdot,
                    Chain& chain) {
  chain.base = q.head<2>();
  chain.theta = q[index::base_theta];
  chain.cos_theta = std::cos(chain.theta);
  chain.sin_theta = std::sin(chain.theta);
  const double c = chain.cos_theta;
  const double s = chain.sin_theta;
  const double theta_rate = qdot[index::base_theta];

  for (int k = 0; k < kArms; ++k) {
    const ArmParameters& arm = params.arms[k];
    ArmChain& out = chain.arms[k];

    // Shoulder: fixed on the base; a point at r from p_b has bias -thetadot^2 r.
    const Vec2 shoulder_offset{c * arm.shoulder.x() - s * arm.shoulder.y(),
                               s * arm.shoulder.x() + c * arm.shoulder.y()};
    out.joint[0] = chain.base + shoulder_offset;
    if constexpr (bias) out.joint_bias[0] = -theta_rate * theta_rate * shoulder_offset;

    // docs/MODEL.md §2: absolute direction of link j = 90 deg + theta + sum_{i<=j} phi_i.
    double alpha = std::numbers::pi / 2 + chain.theta;
    double alpha_rate = theta_rate;
    for (int j = 0; j < kLinksPerArm; ++j) {
      const LinkParameters& link = arm.links[j];
      alpha += q[index::arm(k) + j];
      alpha_rate += qdot[index::arm(k) + j];
      const Vec2 u{std::cos(alpha), std::sin(alpha)};
      out.com[j] = out.joint[j] + link.com_ratio * link.length * u;
      out.joint[j + 1] = out.joint[j] + link.length * u;
      if constexpr (bias) {
        // Bias acceleration of a chain point: -sum_k L_k alpha_dot_k^2 u(alpha_k).
        const Vec2 centripetal = -alpha_rate * alpha_rate * u;
        out.com_bias[j] = out.joint_bias[j] + link.com_ratio * link.length * centripetal;
        out.joint_bias[j + 1] = out.joint_bias[j] + link.length * centripetal;
      }
      out.angle[j] = alpha;
      out.rate[j] = alpha_rate;
    }
  }
}

template void evaluate_chain<true>(const PlantParameters&, const RobotVector&, const RobotVector&,
                                   Chain&);
template void evaluate_chain<false>(const PlantParameters&, const RobotVector&, const RobotVector&,
                                    Chain&);

Vec2 point_velocity(const Chain& chain, const RobotVector& qdot, int arm, int link, const Vec2& p) {
  Vec2 v = qdot.head<2>() + perp(p - chain.base) * qdot[index::base_theta];
  for (int i = 0; i <= link; ++i) {
    v += perp(p - chain.arms[arm].joint[i]) * qdot[index::arm(arm) + i];
  }
  return v;
}

}  // namespace dualcap::plant::detail
