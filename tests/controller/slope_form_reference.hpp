// The paper's path-tracking law written literally with slopes and intercepts (Eqs. 10-22),
// kept only as an independent reference for the vector form in controller/.
#pragma once

#include "dualcap/planar.hpp"

namespace dualcap::controller::testing {

struct SlopeFormResult {
  double a_t = 0.0, b_t = 0.0;           // target path y = a_t x + b_t (Eqs. 10-12)
  double a_h = 0.0, b_h = 0.0;           // hand path y = a_h x + b_h (Eqs. 14-16)
  Vec2 contact_point = Vec2::Zero();     // x_p
  Vec2 confluence_point = Vec2::Zero();  // Q (Eq. 17)
  double hand_speed = 0.0;               // Eq. (19)
  Vec2 hand_velocity = Vec2::Zero();     // Eq. (22), the printed + sign
};

// Defined only for xdot_t != 0, ydot_t != 0, theta_h != 90 deg, a_t tan theta_h != 1, a_t != a_h.
SlopeFormResult slope_form(double tracking_angle, double speed_ratio, double contact_angle,
                           double target_radius, const Vec2& hand, const Vec2& target_position,
                           const Vec2& target_velocity);

}  // namespace dualcap::controller::testing
