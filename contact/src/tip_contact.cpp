// Tip-sphere / target-disc contact, Sec. 3 of the paper in vector form (docs/MODEL.md §3, errata 1.2-1.3).
//
// How the paper's Eqs. (7)-(9) map onto the vectors used here:
//   The paper's contact frame Σ_P' has e_P'x = (cos θ_p, sin θ_p), the outward normal of the target
//   at the contact point (θ_p = direction of P seen from the target centre), and e_P'y its tangent.
//   Our n points from the tip centre to the target centre, so n = -e_P'x. Eq. (7),
//   |F_n| (cos θ_p, sin θ_p), is therefore the normal force on the tip; the target gets |F_n| n.
//   Eq. (8) as printed, (-sin θ_p, -cos θ_p), is not orthogonal to e_P'x (errata 1.3); the tangent is
//   e_P'y = (-sin θ_p, cos θ_p) = perp(e_P'x). We use t = perp(n) = -e_P'y: the sign of t is a
//   convention that cancels in -sgn(v · t) μ |F_n| t, so the friction force is the paper's.
//   Eq. (9) is then F_on_target = F_n n + F_t, and the tip gets -F_on_target.
#include "dualcap/contact/tip_contact.hpp"

#include <cmath>

#include "dualcap/field_checks.hpp"

namespace dualcap::contact {

void ContactParameters::validate() const {
  checks::require_non_negative("ContactParameters.stiffness", stiffness);
  checks::require_non_negative("ContactParameters.damping", damping);
  checks::require_non_negative("ContactParameters.friction", friction);
  checks::require_positive("ContactParameters.tip_radius", tip_radius);
  checks::require_positive("ContactParameters.target_radius", target_radius);
  checks::require_non_negative("ContactParameters.friction_regularisation", friction_regularisation);
  if (normal_law != NormalLaw::clamped && normal_law != NormalLaw::literal) {
    checks::reject("ContactParameters.normal_law", "clamped or literal",
                   static_cast<double>(static_cast<int>(normal_law)));
  }
}

namespace {

// Eq. (3)/(4): linear spring-damper along the normal. The clamp keeps the damper from pulling the
// bodies together while they separate (docs/MODEL.md §3); the literal form is Eq. (3) as printed.
double normal_force_magnitude(const ContactParameters& p, double delta, double delta_dot) {
  const double spring_damper = p.stiffness * delta + p.damping * delta_dot;  // Eq. (3)
  return p.normal_law == NormalLaw::clamped ? std::fmax(0.0, spring_damper) : spring_damper;
}

// Eq. (6), or its tanh regularisation when a regularisation velocity is given. The exact sign
// gives full friction for any nonzero slip, rounding noise included: that is the paper's model.
double slip_sign(const ContactParameters& p, double slip) {
  if (p.friction_regularisation > 0.0) return std::tanh(slip / p.friction_regularisation);
  return static_cast<double>((slip > 0.0) - (slip < 0.0));
}

}  // namespace

ContactResult evaluate_tip_contact(const ContactParameters& params, const BodyState2& tip,
                                   const BodyState2& target) {
  ContactResult r;
  const Vec2 centre_offset = target.position - tip.position;
  const double centre_distance = centre_offset.norm();
  // Coincident centres leave the line of centres undefined; +x of the inertial frame is an
  // arbitrary but deterministic choice that keeps every output finite. The threshold is far below
  // any physical overlap (the radii are ~0.1 m) and well above rounding noise of positions.
  constexpr double coincident_tolerance = 1e-12;
  r.normal = centre_distance > coincident_tolerance ? Vec2(centre_offset / centre_distance)
                                                    : Vec2(1.0, 0.0);
  const Vec2& n = r.normal;

  r.penetration = params.tip_radius + params.target_radius - centre_distance;  // delta, Eq. (2)
  r.penetration_rate = -n.dot(target.velocity - tip.velocity);                 // delta_dot
  // The point halfway through the overlap, on the line of centres: it lies on both surfaces when
  // they just touch, and splits the overlap symmetrically otherwise.
  r.contact_point = tip.position + (params.tip_radius - 0.5 * r.penetration) * n;
  const Vec2 lever_target = r.contact_point - target.position;
  const Vec2 lever_tip = r.contact_point - tip.position;
  r.contact_angle = std::atan2(lever_target.y(), lever_target.x());  // theta_p

  // Relative sliding velocity of the material points at P, target relative to tip, along t;
  // both spins enter (the tip sphere turns with link 3).
  const Vec2 t = perp(n);  // Eq. (8) with errata 1.3 (sign convention: see the file comment)
  const Vec2 target_point_velocity = target.velocity + cross(target.angular_velocity, lever_target);
  const Vec2 tip_point_velocity = tip.velocity + cross(tip.angular_velocity, lever_tip);
  r.slip_velocity = (target_point_velocity - tip_point_velocity).dot(t);  // v_py

  r.in_contact = r.penetration > 0.0;
  if (!r.in_contact) return r;

  r.normal_force = normal_force_magnitude(params, r.penetration, r.penetration_rate);
  const double friction_magnitude = params.friction * std::fabs(r.normal_force);
  const Vec2 friction_on_target = -slip_sign(params, r.slip_velocity) * friction_magnitude * t;  // Eq. (5)
  const Vec2 force_on_target = r.normal_force * n + friction_on_target;  // Eqs. (4), (7), (9)

  r.on_target.force = force_on_target;
  r.on_target.moment = cross(lever_target, force_on_target);
  r.on_tip.force = -force_on_target;
  r.on_tip.moment = cross(lever_tip, r.on_tip.force);
  return r;
}

}  // namespace dualcap::contact
