#include "chain.hpp"

#include <cmath>
#include <numbers>

namespace dualcap::plant::detail {
namespace {

// Point p moved by the base (x, y, theta) and by the first `joints_moving` joints of `arm`:
//   v = xdot_b + perp(p - p_b) thetadot + sum_i perp(p - p_i) phidot_i.
void fill_point_jacobian(const Vec2& p, const Vec2& base, int arm, int joints_moving,
                         const std::array<ChainPoint, kLinksPerArm + 1>& joints, ChainPoint& out) {
  out.position = p;
  out.jv.setZero();
  out.jw.setZero();
  out.jv(0, index::base_x) = 1.0;
  out.jv(1, index::base_y) = 1.0;
  out.jv.col(index::base_theta) = perp(p - base);
  out.jw(index::base_theta) = 1.0;
  for (int i = 0; i < joints_moving; ++i) {
    out.jv.col(index::arm(arm) + i) = perp(p - joints[i].position);
    out.jw(index::arm(arm) + i) = 1.0;
  }
}

}  // namespace

void evaluate_chain(const PlantParameters& params, const RobotVector& q, const RobotVector& qdot,
                    Chain& chain) {
  const Vec2 base = q.head<2>();
  const double theta = q[index::base_theta];
  const double theta_rate = qdot[index::base_theta];
  const double c = std::cos(theta);
  const double s = std::sin(theta);

  ChainPoint& base_com = chain.body_com[0];
  base_com.position = base;
  base_com.angle = theta;
  base_com.jv.setZero();
  base_com.jv(0, index::base_x) = 1.0;
  base_com.jv(1, index::base_y) = 1.0;
  base_com.jw.setZero();
  base_com.jw(index::base_theta) = 1.0;
  base_com.bias.setZero();

  for (int k = 0; k < kArms; ++k) {
    const ArmParameters& arm = params.arms[k];
    auto& joints = chain.joints[k];

    // Shoulder: fixed on the base; a point at r from p_b has bias -thetadot^2 r.
    const Vec2 shoulder_offset{c * arm.shoulder.x() - s * arm.shoulder.y(),
                               s * arm.shoulder.x() + c * arm.shoulder.y()};
    fill_point_jacobian(base + shoulder_offset, base, k, 0, joints, joints[0]);
    joints[0].angle = theta;
    joints[0].bias = -theta_rate * theta_rate * shoulder_offset;

    // NOTES.md §2: absolute direction of link j = 90 deg + theta + sum_{i<=j} phi_i.
    double alpha = std::numbers::pi / 2 + theta;
    double alpha_rate = theta_rate;
    for (int j = 0; j < kLinksPerArm; ++j) {
      const LinkParameters& link = arm.links[j];
      alpha += q[index::arm(k) + j];
      alpha_rate += qdot[index::arm(k) + j];
      const Vec2 u{std::cos(alpha), std::sin(alpha)};
      // Bias acceleration of a chain point: -sum_k L_k alpha_dot_k^2 u(alpha_k).
      const Vec2 centripetal = -alpha_rate * alpha_rate * u;

      ChainPoint& com = chain.body_com[body_index(k, j)];
      fill_point_jacobian(joints[j].position + link.com_ratio * link.length * u, base, k, j + 1,
                          joints, com);
      com.angle = alpha;
      com.bias = joints[j].bias + link.com_ratio * link.length * centripetal;

      ChainPoint& next = joints[j + 1];
      fill_point_jacobian(joints[j].position + link.length * u, base, k, j + 1, joints, next);
      next.angle = alpha;
      next.bias = joints[j].bias + link.length * centripetal;
    }
    chain.tip_rate[k] = alpha_rate;
  }
}

}  // namespace dualcap::plant::detail
