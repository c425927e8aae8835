// Contact between a hand-tip sphere and the target disc (Sec. 3, Eqs. 2-9; docs/MODEL.md §3).
// Pure functions of the given states: no hidden state.
#pragma once

#include "dualcap/planar.hpp"

namespace dualcap::contact {

enum class NormalLaw {
  clamped,  // F_n = max(0, k delta + c delta_dot): never pulls (default, docs/MODEL.md §3)
  literal,  // F_n = k delta + c delta_dot while delta > 0, Eq. (3) as printed
};

struct ContactParameters {
  double stiffness = 900.0;     // k_p, N/m
  double damping = 6.0;         // c_p, N s/m
  double friction = 0.1;        // mu, dynamic Coulomb coefficient
  double tip_radius = 0.1;      // m (d = 0.2 m)
  double target_radius = 0.1;   // m (r_t)
  NormalLaw normal_law = NormalLaw::clamped;
  double friction_regularisation = 0.0;  // m/s; > 0 replaces sgn(v) by tanh(v / this)
  void validate() const;  // throws std::invalid_argument naming the field
};

struct ContactResult {
  bool in_contact = false;
  double penetration = 0.0;       // delta, m (> 0 in contact)
  double penetration_rate = 0.0;  // delta_dot, m/s
  double normal_force = 0.0;      // |F_n| with sign as the law gives it (clamped: >= 0), N
  double slip_velocity = 0.0;     // v_py: target material relative to tip material at P along
                                  // t = perp(normal), m/s (filled also when apart)
  double contact_angle = 0.0;     // theta_p: direction of the contact point from the target centre, rad
  Vec2 contact_point = Vec2::Zero();  // P = p_h + (r_s - delta/2) n: the middle of the overlap
                                      // (of the gap when apart), on the line of centres
  Vec2 normal = Vec2::Zero();     // unit, from the tip centre towards the target centre;
                                  // +x when the centres coincide
  Wrench2 on_tip;                 // moment about the tip-sphere centre
  Wrench2 on_target;              // moment about the target's centre of mass
};

// tip: tip-sphere centre pose and twist (angular velocity of link 3); target: centre of mass.
// Kinematic fields (penetration, rates, P, normal, theta_p, slip) are filled in every case; forces
// and moments are zero unless in_contact (delta > 0). Parameters are validated once by their owner
// (ContactParameters::validate); this per-step function does not check them and allocates nothing.
ContactResult evaluate_tip_contact(const ContactParameters& params, const BodyState2& tip,
                                   const BodyState2& target);

}  // namespace dualcap::contact
