// A tip body and a target body, free (or the tip held fixed), coupled only by the contact
// wrench and integrated with classical RK4. Test-side reference integrator: it shares nothing with
// the plant, so the contact model is checked on its own.
#pragma once

#include <Eigen/Core>

#include "dualcap/contact/tip_contact.hpp"

namespace dualcap::contact::test {

struct RigidBody {
  double mass = 1.0;
  double inertia = 1.0;  // about the reference point (centre)
  bool fixed = false;    // held in place: infinite mass and inertia
};

// [x, y, angle, vx, vy, omega] of the tip, then of the target.
using PairState = Eigen::Matrix<double, 12, 1>;

inline BodyState2 body_state(const PairState& s, int first) {
  BodyState2 b;
  b.position = {s[first], s[first + 1]};
  b.angle = s[first + 2];
  b.velocity = {s[first + 3], s[first + 4]};
  b.angular_velocity = s[first + 5];
  return b;
}
inline BodyState2 tip_state(const PairState& s) { return body_state(s, 0); }
inline BodyState2 target_state(const PairState& s) { return body_state(s, 6); }

inline PairState pair_state(const BodyState2& tip, const BodyState2& target) {
  PairState s;
  s << tip.position, tip.angle, tip.velocity, tip.angular_velocity, target.position, target.angle,
      target.velocity, target.angular_velocity;
  return s;
}

// Integrals over one step, with the weights RK4 uses for the velocities: the impulse quadrature
// that matches the momentum change of the step.
struct StepIntegrals {
  double normal_impulse = 0.0;             // Int F_n dt
  double normal_impulse_target_lever = 0.0;  // Int F_n |P - p_t| dt
  double normal_impulse_tip_lever = 0.0;     // Int F_n |P - p_h| dt
};

class TwoBodyRk4 {
 public:
  TwoBodyRk4(const ContactParameters& params, const RigidBody& tip, const RigidBody& target)
      : params_(params), tip_(tip), target_(target) {}

  PairState step(const PairState& s, double h, StepIntegrals& integrals) const {
    Stage k1 = derivative(s);
    Stage k2 = derivative(s + 0.5 * h * k1.rate);
    Stage k3 = derivative(s + 0.5 * h * k2.rate);
    Stage k4 = derivative(s + h * k3.rate);
    const auto weighted = [&](auto field) {
      return h / 6.0 * (field(k1) + 2.0 * field(k2) + 2.0 * field(k3) + field(k4));
    };
    integrals.normal_impulse += weighted([](const Stage& k) { return k.normal_force; });
    integrals.normal_impulse_target_lever +=
        weighted([](const Stage& k) { return k.normal_force * k.target_lever; });
    integrals.normal_impulse_tip_lever += weighted([](const Stage& k) { return k.normal_force * k.tip_lever; });
    return s + h / 6.0 * (k1.rate + 2.0 * k2.rate + 2.0 * k3.rate + k4.rate);
  }

 private:
  struct Stage {
    PairState rate;
    double normal_force;
    double target_lever;
    double tip_lever;
  };

  Stage derivative(const PairState& s) const {
    const ContactResult c = evaluate_tip_contact(params_, tip_state(s), target_state(s));
    Stage k{};
    k.rate.setZero();
    accelerate(s, 0, tip_, c.on_tip, k.rate);
    accelerate(s, 6, target_, c.on_target, k.rate);
    k.normal_force = c.normal_force;
    k.target_lever = (c.contact_point - target_state(s).position).norm();
    k.tip_lever = (c.contact_point - tip_state(s).position).norm();
    return k;
  }

  static void accelerate(const PairState& s, int first, const RigidBody& body, const Wrench2& w,
                         PairState& rate) {
    if (body.fixed) return;
    rate.segment<3>(first) = s.segment<3>(first + 3);
    rate[first + 3] = w.force.x() / body.mass;
    rate[first + 4] = w.force.y() / body.mass;
    rate[first + 5] = w.moment / body.inertia;
  }

  ContactParameters params_;
  RigidBody tip_;
  RigidBody target_;
};

}  // namespace dualcap::contact::test
