#include "slope_form_reference.hpp"

#include <cmath>

namespace dualcap::controller::testing {

SlopeFormResult slope_form(double tracking_angle, double speed_ratio, double contact_angle,
                           double target_radius, const Vec2& hand, const Vec2& target_position,
                           const Vec2& target_velocity) {
  SlopeFormResult r;
  const double x_h = hand.x(), y_h = hand.y();
  const double x_t = target_position.x(), y_t = target_position.y();
  const double xd_t = target_velocity.x(), yd_t = target_velocity.y();
  const double cp = std::cos(contact_angle), sp = std::sin(contact_angle);

  r.a_t = yd_t / xd_t;  // Eq. (10)
  if (x_h > x_t) {      // Eq. (11)
    r.b_t = (y_t + target_radius * sp) - r.a_t * (x_t + target_radius * cp);
    r.contact_point = {x_t + target_radius * cp, y_t + target_radius * sp};
  } else {
    r.b_t = (y_t - target_radius * sp) - r.a_t * (x_t - target_radius * cp);
    r.contact_point = {x_t - target_radius * cp, y_t - target_radius * sp};
  }
  const double tan_h = std::tan(tracking_angle);
  r.a_h = (r.a_t + tan_h) / (1.0 - r.a_t * tan_h);          // Eq. (14)
  r.b_h = -r.a_h * x_h + y_h;                               // Eq. (15)
  r.confluence_point = {(r.b_h - r.b_t) / (r.a_t - r.a_h),  // Eq. (17)
                        (r.a_t * r.b_h - r.a_h * r.b_t) / (r.a_t - r.a_h)};
  const Vec2& q = r.confluence_point;
  r.hand_speed = speed_ratio * (q - hand).norm() / (q - r.contact_point).norm() *
                 target_velocity.norm();  // Eq. (19)
  const double root = std::sqrt(1.0 + r.a_h * r.a_h);
  r.hand_velocity = {r.hand_speed / root, r.a_h * r.hand_speed / root};  // Eq. (22)
  return r;
}

}  // namespace dualcap::controller::testing
