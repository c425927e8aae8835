// Distance between the target disc and the robot base rectangle, for the outcome rules.
#pragma once

#include "dualcap/planar.hpp"

namespace dualcap::contact {

struct BaseGeometry {
  double width = 0.32;  // m along base x
  double depth = 0.22;  // m along base y
  void validate() const;  // throws std::invalid_argument naming the field (both must be > 0)
};

// Signed distance from the target disc's surface to the base rectangle: > 0 apart, <= 0 touching
// or overlapping. base_pose: centre of mass position and angle of the base.
// The rectangle is centred on base_position (docs/MODEL.md §2). Geometry is validated once by its
// owner (BaseGeometry::validate); this per-step function does not check it.
double target_base_distance(const BaseGeometry& base, const Vec2& base_position, double base_angle,
                            const Vec2& target_center, double target_radius);

}  // namespace dualcap::contact
