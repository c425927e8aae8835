// Static properties of evaluate_tip_contact: geometry, normal law, friction direction and the
// balance of the two wrenches. Expectations are built from trigonometry in the test, not from the
// library's own helpers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "dualcap/contact/tip_contact.hpp"

namespace dualcap::contact {
namespace {

using std::numbers::pi;

BodyState2 body_at(double x, double y, double vx = 0.0, double vy = 0.0, double omega = 0.0) {
  BodyState2 b;
  b.position = {x, y};
  b.velocity = {vx, vy};
  b.angular_velocity = omega;
  return b;
}

// Target placed from the tip centre along direction `angle` so that the discs overlap by `delta`.
BodyState2 target_overlapping(const ContactParameters& p, const BodyState2& tip, double angle,
                              double delta) {
  const double d = p.tip_radius + p.target_radius - delta;
  return body_at(tip.position.x() + d * std::cos(angle), tip.position.y() + d * std::sin(angle));
}

TEST(TipContact, ApartGivesNoForceAndNoMoment) {
  const ContactParameters p;
  const BodyState2 tip = body_at(0.0, 0.0, 0.3, 0.0, 1.0);
  const BodyState2 target = body_at(0.2001, 0.0, -0.3, 0.0, 3.0);  // 0.1 mm gap, closing fast
  const ContactResult r = evaluate_tip_contact(p, tip, target);
  EXPECT_FALSE(r.in_contact);
  EXPECT_NEAR(r.penetration, -1e-4, 1e-12);
  EXPECT_NEAR(r.penetration_rate, 0.6, 1e-12);  // closing: delta grows
  EXPECT_EQ(r.normal_force, 0.0);
  EXPECT_EQ(r.on_target.force, Vec2::Zero());
  EXPECT_EQ(r.on_tip.force, Vec2::Zero());
  EXPECT_EQ(r.on_target.moment, 0.0);
  EXPECT_EQ(r.on_tip.moment, 0.0);
}

TEST(TipContact, JustTouchingIsNotContact) {
  const ContactParameters p;
  const ContactResult r = evaluate_tip_contact(p, body_at(0.0, 0.0), body_at(0.0, 0.2));
  EXPECT_FALSE(r.in_contact);
  EXPECT_EQ(r.on_target.force, Vec2::Zero());
}

TEST(TipContact, GeometryOfTheOverlap) {
  const ContactParameters p;
  const double delta = 0.004;
  const BodyState2 tip = body_at(0.3, -0.2);
  const BodyState2 target = target_overlapping(p, tip, pi / 2.0, delta);  // target straight above
  const ContactResult r = evaluate_tip_contact(p, tip, target);
  ASSERT_TRUE(r.in_contact);
  EXPECT_NEAR(r.penetration, delta, 1e-14);
  EXPECT_NEAR(r.normal.x(), 0.0, 1e-14);
  EXPECT_NEAR(r.normal.y(), 1.0, 1e-14);
  // Halfway between the tip surface (y = -0.1) and the target surface (y = -0.1 - delta).
  EXPECT_NEAR(r.contact_point.x(), 0.3, 1e-14);
  EXPECT_NEAR(r.contact_point.y(), -0.2 + 0.1 - delta / 2.0, 1e-14);
  EXPECT_NEAR(r.contact_angle, -pi / 2.0, 1e-12);  // P is below the target centre
  // Static overlap: spring only, straight up on the target.
  EXPECT_NEAR(r.normal_force, p.stiffness * delta, 1e-12);
  EXPECT_NEAR(r.on_target.force.y(), p.stiffness * delta, 1e-12);
  EXPECT_NEAR(r.on_target.force.x(), 0.0, 1e-14);
}

TEST(TipContact, PositiveNormalForcePushesTargetAwayFromTip) {
  const ContactParameters p;
  const BodyState2 tip = body_at(0.0, 0.0, 0.1, 0.0);
  const BodyState2 target = target_overlapping(p, tip, 0.0, 0.002);
  const ContactResult r = evaluate_tip_contact(p, tip, target);
  ASSERT_TRUE(r.in_contact);
  // delta_dot = tip closing speed; F_n = k delta + c delta_dot, Eq. (3).
  EXPECT_NEAR(r.penetration_rate, 0.1, 1e-14);
  EXPECT_NEAR(r.normal_force, 900.0 * 0.002 + 6.0 * 0.1, 1e-12);
  EXPECT_GT(r.on_target.force.x(), 0.0);
  EXPECT_LT(r.on_tip.force.x(), 0.0);
}

TEST(TipContact, ClampedLawNeverPullsLiteralLawDoes) {
  ContactParameters p;
  const BodyState2 tip = body_at(0.0, 0.0);
  // Separating at 0.5 m/s with 1 mm overlap: k delta + c delta_dot = 0.9 - 3.0 < 0.
  BodyState2 target = target_overlapping(p, tip, 0.0, 0.001);
  target.velocity = {0.5, 0.0};
  const ContactResult clamped = evaluate_tip_contact(p, tip, target);
  ASSERT_TRUE(clamped.in_contact);
  EXPECT_EQ(clamped.normal_force, 0.0);
  EXPECT_EQ(clamped.on_target.force, Vec2::Zero());

  p.normal_law = NormalLaw::literal;
  const ContactResult literal = evaluate_tip_contact(p, tip, target);
  EXPECT_NEAR(literal.normal_force, 900.0 * 0.001 - 6.0 * 0.5, 1e-12);
  EXPECT_LT(literal.on_target.force.x(), 0.0);  // pulled back towards the tip
  EXPECT_GT(literal.on_tip.force.x(), 0.0);

  // While pulling, friction still has magnitude mu |F_n| and still opposes the slip.
  target.velocity.y() = 0.2;  // target slides along +y = t
  const ContactResult pulling = evaluate_tip_contact(p, tip, target);
  ASSERT_LT(pulling.normal_force, 0.0);
  ASSERT_GT(pulling.slip_velocity, 0.0);
  EXPECT_NEAR(pulling.on_target.force.y(), -p.friction * std::fabs(pulling.normal_force), 1e-12);
}

TEST(TipContact, ClampedNormalForceIsNeverNegativeOverRandomStates) {
  const ContactParameters p;
  std::mt19937 rng(20240611u);
  std::uniform_real_distribution<double> angle(-pi, pi);
  std::uniform_real_distribution<double> overlap(1e-6, 0.02);
  std::uniform_real_distribution<double> speed(-1.0, 1.0);
  int pulling_cases = 0;
  for (int i = 0; i < 2000; ++i) {
    const BodyState2 tip = body_at(speed(rng), speed(rng), speed(rng), speed(rng), 3.0 * speed(rng));
    BodyState2 target = target_overlapping(p, tip, angle(rng), overlap(rng));
    target.velocity = {speed(rng), speed(rng)};
    target.angular_velocity = 3.0 * speed(rng);
    const ContactResult r = evaluate_tip_contact(p, tip, target);
    ASSERT_TRUE(r.in_contact);
    EXPECT_GE(r.normal_force, 0.0);
    EXPECT_GE(r.on_target.force.dot(r.normal), 0.0);
    if (p.stiffness * r.penetration + p.damping * r.penetration_rate < 0.0) ++pulling_cases;
  }
  EXPECT_GT(pulling_cases, 100);  // the sample did exercise the clamp
}

// Errata 1.3: the tangent of n = (cos, sin) is (-sin, cos). The printed Eq. (8), (-sin, -cos),
// is not orthogonal at 37 degrees and would fail these checks.
TEST(TipContact, FrictionIsTangentialForObliqueNormal) {
  ContactParameters p;
  const double angle = 37.0 * pi / 180.0;
  const double delta = 0.003;
  const double spin = 3.0;
  const BodyState2 tip = body_at(0.1, 0.05);
  BodyState2 target = target_overlapping(p, tip, angle, delta);
  target.angular_velocity = spin;
  const ContactResult r = evaluate_tip_contact(p, tip, target);
  ASSERT_TRUE(r.in_contact);

  const double c = std::cos(angle);
  const double s = std::sin(angle);
  EXPECT_NEAR(r.normal.x(), c, 1e-14);
  EXPECT_NEAR(r.normal.y(), s, 1e-14);
  EXPECT_NEAR(r.contact_angle, angle - pi, 1e-12);

  // Target material at P = centre - (r_t - delta/2)(c, s) moves with spin x lever; along the
  // tangent (-s, c) that is -spin (r_t - delta/2).
  const double lever = p.target_radius - delta / 2.0;
  EXPECT_NEAR(r.slip_velocity, -spin * lever, 1e-12);  // t = perp(n) = (-s, c)
  const double fn = p.stiffness * delta;
  ASSERT_NEAR(r.normal_force, fn, 1e-12);
  // Friction on the target opposes its material's slip: slip along (-s, c) is negative, so the
  // friction points along +(-s, c).
  const Vec2 expected(fn * c + p.friction * fn * -s, fn * s + p.friction * fn * c);
  EXPECT_NEAR(r.on_target.force.x(), expected.x(), 1e-12);
  EXPECT_NEAR(r.on_target.force.y(), expected.y(), 1e-12);
  const Vec2 friction = r.on_target.force - r.normal_force * Vec2(c, s);
  EXPECT_NEAR(friction.dot(Vec2(c, s)), 0.0, 1e-12);
  EXPECT_NEAR(friction.norm(), p.friction * fn, 1e-12);
  // Moment on the target comes from friction alone: |F_t| * lever, decelerating the spin.
  EXPECT_NEAR(r.on_target.moment, -p.friction * fn * lever, 1e-12);
}

// Power of the friction force over both bodies (normal part removed) is -mu |F_n| |v_slip|.
TEST(TipContact, FrictionDissipatesOverRandomStates) {
  for (const double regularisation : {0.0, 0.01}) {
    ContactParameters p;
    p.friction = 0.3;
    p.friction_regularisation = regularisation;
    std::mt19937 rng(7u);
    std::uniform_real_distribution<double> angle(-pi, pi);
    std::uniform_real_distribution<double> overlap(1e-5, 0.01);
    std::uniform_real_distribution<double> speed(-0.5, 0.5);
    for (int i = 0; i < 2000; ++i) {
      const BodyState2 tip = body_at(0.0, 0.0, speed(rng), speed(rng), 6.0 * speed(rng));
      BodyState2 target = target_overlapping(p, tip, angle(rng), overlap(rng));
      target.velocity = {speed(rng), speed(rng)};
      target.angular_velocity = 6.0 * speed(rng);
      const ContactResult r = evaluate_tip_contact(p, tip, target);
      ASSERT_TRUE(r.in_contact);
      const double total_power = r.on_target.force.dot(target.velocity) +
                                 r.on_target.moment * target.angular_velocity +
                                 r.on_tip.force.dot(tip.velocity) + r.on_tip.moment * tip.angular_velocity;
      // Normal force times the normal relative velocity of the centres (-delta_dot).
      const Vec2 u = (target.position - tip.position).normalized();
      const double normal_power = r.normal_force * u.dot(target.velocity - tip.velocity);
      const double friction_power = total_power - normal_power;
      EXPECT_LE(friction_power, 1e-12);
      if (regularisation == 0.0) {
        EXPECT_NEAR(friction_power, -p.friction * r.normal_force * std::fabs(r.slip_velocity), 1e-10);
      }
    }
  }
}

TEST(TipContact, TargetSpinAloneMakesSlip) {
  const ContactParameters p;
  const double delta = 0.002;
  const BodyState2 tip = body_at(0.0, 0.0);
  BodyState2 target = target_overlapping(p, tip, 0.0, delta);  // target on +x
  target.angular_velocity = 2.0;
  const ContactResult r = evaluate_tip_contact(p, tip, target);
  // P is left of the target centre; spinning CCW its material there moves in -y; t = +y.
  EXPECT_NEAR(r.slip_velocity, -2.0 * (p.target_radius - delta / 2.0), 1e-14);
  EXPECT_GT(r.on_target.force.y(), 0.0);
  EXPECT_LT(r.on_target.moment, 0.0);
}

TEST(TipContact, TipSpinAloneMakesSlip) {
  const ContactParameters p;
  const double delta = 0.002;
  BodyState2 tip = body_at(0.0, 0.0);
  tip.angular_velocity = 1.5;
  const BodyState2 target = target_overlapping(p, tip, 0.0, delta);
  const ContactResult r = evaluate_tip_contact(p, tip, target);
  // Tip material at P (right of the tip centre) moves in +y, so the target slips in -y.
  EXPECT_NEAR(r.slip_velocity, -1.5 * (p.tip_radius - delta / 2.0), 1e-14);
  EXPECT_GT(r.on_target.force.y(), 0.0);  // friction drags the target along with the tip surface
  EXPECT_LT(r.on_tip.moment, 0.0);        // and brakes the tip's spin
}

// Counter-rotating discs whose surfaces move together at P roll without slip. The exact sgn of
// Eq. (6) turns rounding noise in a zero slip into full friction, so the friction check uses a
// (tiny) regularisation velocity.
TEST(TipContact, RollingWithoutSlipHasNoFriction) {
  ContactParameters p;
  p.friction_regularisation = 1e-6;
  const double delta = 0.002;
  const double target_spin = 3.0;
  BodyState2 tip = body_at(0.0, 0.0);
  BodyState2 target = target_overlapping(p, tip, 0.7, delta);
  target.angular_velocity = target_spin;
  tip.angular_velocity = -target_spin * (p.target_radius - delta / 2.0) / (p.tip_radius - delta / 2.0);
  const ContactResult r = evaluate_tip_contact(p, tip, target);
  ASSERT_TRUE(r.in_contact);
  EXPECT_NEAR(r.slip_velocity, 0.0, 1e-15);
  EXPECT_NEAR(r.on_target.moment, 0.0, 1e-9);
  EXPECT_NEAR(cross(r.normal, r.on_target.force), 0.0, 1e-9);
  // With the tip not turning, the same state slips: the tip's spin is what cancelled it.
  tip.angular_velocity = 0.0;
  const ContactResult sliding = evaluate_tip_contact(p, tip, target);
  EXPECT_NEAR(sliding.slip_velocity, -target_spin * (p.target_radius - delta / 2.0), 1e-14);
  EXPECT_NEAR(std::fabs(cross(sliding.normal, sliding.on_target.force)), p.friction * sliding.normal_force, 1e-9);
}

TEST(TipContact, WrenchesAreEqualOppositeAndConserveAngularMomentum) {
  ContactParameters p;
  p.friction = 0.4;
  std::mt19937 rng(99u);
  std::uniform_real_distribution<double> angle(-pi, pi);
  std::uniform_real_distribution<double> overlap(1e-5, 0.01);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const BodyState2 tip = body_at(u(rng), u(rng), u(rng), u(rng), 5.0 * u(rng));
    BodyState2 target = target_overlapping(p, tip, angle(rng), overlap(rng));
    target.velocity = {u(rng), u(rng)};
    target.angular_velocity = 5.0 * u(rng);
    const ContactResult r = evaluate_tip_contact(p, tip, target);
    ASSERT_TRUE(r.in_contact);
    EXPECT_NEAR((r.on_tip.force + r.on_target.force).norm(), 0.0, 1e-13);
    for (const Vec2& origin : {Vec2(0.0, 0.0), Vec2(3.0, -2.0), Vec2(u(rng), u(rng))}) {
      const double torque = cross(tip.position - origin, r.on_tip.force) + r.on_tip.moment +
                            cross(target.position - origin, r.on_target.force) + r.on_target.moment;
      EXPECT_NEAR(torque, 0.0, 1e-12);
    }
    // The moment about each reference point is that of the force at the contact point.
    EXPECT_NEAR(r.on_target.moment, cross(r.contact_point - target.position, r.on_target.force), 1e-13);
  }
}

TEST(TipContact, CoincidentCentresStayFinite) {
  ContactParameters p;
  BodyState2 tip = body_at(0.5, 0.5, 0.1, -0.2, 1.0);
  BodyState2 target = body_at(0.5, 0.5, 0.0, 0.0, 3.0);
  const ContactResult r = evaluate_tip_contact(p, tip, target);
  ASSERT_TRUE(r.in_contact);
  EXPECT_NEAR(r.penetration, p.tip_radius + p.target_radius, 1e-15);
  EXPECT_NEAR(r.normal.norm(), 1.0, 1e-15);
  EXPECT_TRUE(r.on_target.force.allFinite());
  EXPECT_TRUE(std::isfinite(r.on_target.moment) && std::isfinite(r.on_tip.moment));
  EXPECT_TRUE(std::isfinite(r.slip_velocity) && std::isfinite(r.contact_angle));
  EXPECT_GT(r.normal_force, 0.0);
}

TEST(TipContact, RegularisedFrictionFollowsTanh) {
  ContactParameters p;
  p.friction_regularisation = 0.01;
  const double delta = 0.002;
  BodyState2 tip = body_at(0.0, 0.0);
  BodyState2 target = target_overlapping(p, tip, 0.0, delta);
  target.velocity = {0.0, 0.005};  // slip +0.005 m/s along t = +y
  const ContactResult r = evaluate_tip_contact(p, tip, target);
  ASSERT_NEAR(r.slip_velocity, 0.005, 1e-15);
  EXPECT_NEAR(r.on_target.force.y(), -p.friction * r.normal_force * std::tanh(0.5), 1e-12);
}

}  // namespace
}  // namespace dualcap::contact
