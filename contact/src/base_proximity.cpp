#include "dualcap/contact/base_proximity.hpp"

#include <algorithm>
#include <cmath>

#include "dualcap/field_checks.hpp"

namespace dualcap::contact {

void BaseGeometry::validate() const {
  checks::require_positive("BaseGeometry.width", width);
  checks::require_positive("BaseGeometry.depth", depth);
}

double target_base_distance(const BaseGeometry& base, const Vec2& base_position, double base_angle,
                            const Vec2& target_center, double target_radius) {
  // Target centre in the base frame: rotate the inertial offset by -base_angle.
  const Vec2 offset = target_center - base_position;
  const double c = std::cos(base_angle);
  const double s = std::sin(base_angle);
  const Vec2 local(c * offset.x() + s * offset.y(), -s * offset.x() + c * offset.y());

  // Signed distance from a point to a centred box: the Euclidean distance to the nearest face,
  // edge or corner outside; minus the depth to the nearest face inside.
  const Vec2 beyond(std::fabs(local.x()) - 0.5 * base.width, std::fabs(local.y()) - 0.5 * base.depth);
  const double outside = beyond.cwiseMax(0.0).norm();
  const double inside = std::min(std::max(beyond.x(), beyond.y()), 0.0);
  return outside + inside - target_radius;
}

}  // namespace dualcap::contact
