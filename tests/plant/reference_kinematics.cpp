#include "reference_kinematics.hpp"

#include <cmath>
#include <numbers>

namespace dualcap::plant::testing {

ReferenceBodies reference_bodies(const PlantParameters& p, const RobotVector& q) {
  ReferenceBodies out;
  const double x = q[0];
  const double y = q[1];
  const double th = q[2];
  out.com[0] = {{x, y}, th};
  out.mass[0] = p.base.mass;
  out.inertia[0] = p.base.inertia;
  for (int k = 0; k < kArms; ++k) {
    const Vec2 s = p.arms[k].shoulder;
    double jx = x + std::cos(th) * s.x() - std::sin(th) * s.y();
    double jy = y + std::sin(th) * s.x() + std::cos(th) * s.y();
    double angle = std::numbers::pi / 2 + th;
    for (int j = 0; j < kLinksPerArm; ++j) {
      const LinkParameters& l = p.arms[k].links[j];
      angle += q[3 + 3 * k + j];
      const int b = 1 + 3 * k + j;
      out.com[b] = {{jx + l.com_ratio * l.length * std::cos(angle),
                     jy + l.com_ratio * l.length * std::sin(angle)},
                    angle};
      out.mass[b] = l.mass;
      out.inertia[b] = l.inertia;
      jx += l.length * std::cos(angle);
      jy += l.length * std::sin(angle);
    }
    out.tip[k] = {{jx, jy}, angle};
  }
  return out;
}

BodyVelocities reference_velocities(const PlantParameters& p, const RobotVector& q,
                                    const RobotVector& qdot, double h) {
  const ReferenceBodies plus = reference_bodies(p, q + h * qdot);
  const ReferenceBodies minus = reference_bodies(p, q - h * qdot);
  BodyVelocities v;
  for (int b = 0; b < 7; ++b) {
    v.velocity[b] = (plus.com[b].position - minus.com[b].position) / (2 * h);
    v.angular_velocity[b] = (plus.com[b].angle - minus.com[b].angle) / (2 * h);
  }
  return v;
}

RobotVector random_configuration(std::mt19937& rng) {
  std::uniform_real_distribution<double> position(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  RobotVector q;
  q << position(rng), position(rng), angle(rng), angle(rng), angle(rng), angle(rng), angle(rng),
      angle(rng), angle(rng);
  return q;
}

RobotVector random_rates(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> rate(-scale, scale);
  RobotVector qdot;
  for (int i = 0; i < kRobotDof; ++i) qdot[i] = rate(rng);
  return qdot;
}

}  // namespace dualcap::plant::testing
