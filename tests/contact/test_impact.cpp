// Impacts integrated in time: restitution and duration against the closed-form clamped
// spring-damper (and docs/MODEL.md §3), spin change by friction, momentum conservation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <string>

#include "two_body_rk4.hpp"

namespace dualcap::contact {
namespace {

using test::PairState;
using test::RigidBody;
using test::StepIntegrals;
using test::TwoBodyRk4;

constexpr double target_mass = 3.55;         // Table 1
constexpr double target_inertia = 0.003583;  // Table 1 (errata 1.5: kept as printed)

// Closed form of m x'' + c x' + k x = 0, x(0) = 0, x'(0) = v0, with the force clamped at zero:
// the force k x + c x' reaches zero at omega_d t = pi - atan(c omega_d / (k - c sigma)); from then
// on the bodies fly apart at constant speed and the overlap closes after c / k more.
struct ClampedImpactReference {
  double force_duration;
  double overlap_duration;
  double restitution;
};

ClampedImpactReference clamped_reference(double k, double c, double m) {
  const double sigma = c / (2.0 * m);
  const double omega_d = std::sqrt(k / m - sigma * sigma);
  EXPECT_GT(k, c * sigma) << "reference assumes the force vanishes in the first half-period";
  const double t_end = (std::numbers::pi - std::atan(c * omega_d / (k - c * sigma))) / omega_d;
  const double rate_ratio =
      std::exp(-sigma * t_end) * (std::cos(omega_d * t_end) - sigma / omega_d * std::sin(omega_d * t_end));
  return {t_end, t_end + c / k, -rate_ratio};
}

struct MeasuredImpact {
  double force_duration = 0.0;
  double overlap_duration = 0.0;
  double restitution = 0.0;
};

// Head-on impact along x; times found by linear interpolation inside the step of each crossing.
MeasuredImpact simulate_head_on(const ContactParameters& p, const RigidBody& tip, double closing_speed) {
  BodyState2 tip0;
  BodyState2 target0;
  const double gap = 1e-4;
  target0.position = {p.tip_radius + p.target_radius + gap, 0.0};
  // Velocities split so that the free pair has no total momentum; a fixed tip stays put.
  const double tip_share = tip.fixed ? 0.0 : target_mass / (target_mass + tip.mass);
  tip0.velocity = {closing_speed * tip_share, 0.0};
  target0.velocity = {-closing_speed * (1.0 - tip_share), 0.0};
  const TwoBodyRk4 pair(p, tip, RigidBody{target_mass, target_inertia, false});

  // Overlap and the unclamped spring-damper value, from the state alone.
  const auto overlap = [&](const PairState& s) { return p.tip_radius + p.target_radius - (s[6] - s[0]); };
  const auto spring_damper = [&](const PairState& s) {
    return p.stiffness * overlap(s) + p.damping * -(s[9] - s[3]);
  };

  const double h = 2e-6;
  PairState s = test::pair_state(tip0, target0);
  const double approach = s[9] - s[3];
  StepIntegrals unused;
  double t = 0.0;
  double t_start = -1.0;
  double t_force_end = -1.0;
  MeasuredImpact m;
  for (int i = 0; i < 1'000'000; ++i) {
    const PairState next = pair.step(s, h, unused);
    const double d0 = overlap(s);
    const double d1 = overlap(next);
    if (t_start < 0.0 && d0 <= 0.0 && d1 > 0.0) t_start = t + h * d0 / (d0 - d1);
    if (t_start >= 0.0 && t_force_end < 0.0 && d1 > 0.0) {
      const double g0 = spring_damper(s);
      const double g1 = spring_damper(next);
      if (g0 > 0.0 && g1 <= 0.0) t_force_end = t + h * g0 / (g0 - g1);
    }
    if (t_start >= 0.0 && d0 > 0.0 && d1 <= 0.0) {
      m.overlap_duration = t + h * d0 / (d0 - d1) - t_start;
      m.force_duration = t_force_end - t_start;
      m.restitution = -(next[9] - next[3]) / approach;
      return m;
    }
    s = next;
    t += h;
  }
  ADD_FAILURE() << "no separation";
  return m;
}

struct HeadOnCase {
  const char* name;
  double effective_mass;
  double notes_duration;     // docs/MODEL.md §3
  double notes_restitution;  // docs/MODEL.md §3
};

void PrintTo(const HeadOnCase& c, std::ostream* os) { *os << c.name; }

class HeadOnImpact : public ::testing::TestWithParam<HeadOnCase> {};

TEST_P(HeadOnImpact, MatchesClosedFormAndNotes) {
  const HeadOnCase& c = GetParam();
  const ContactParameters p;  // k = 900, c = 6, clamped
  // The effective mass 3.55 kg is the target against a tip held fixed; the others are a free tip
  // whose mass makes m_t m_h / (m_t + m_h) the effective mass.
  RigidBody tip;
  if (c.effective_mass >= target_mass) {
    tip.fixed = true;
  } else {
    tip.mass = target_mass * c.effective_mass / (target_mass - c.effective_mass);
    tip.inertia = 0.01;
  }
  const ClampedImpactReference ref = clamped_reference(p.stiffness, p.damping, c.effective_mass);
  for (const double speed : {0.05, 0.3}) {  // linear law: independent of the impact speed
    const MeasuredImpact m = simulate_head_on(p, tip, speed);
    SCOPED_TRACE(speed);
    EXPECT_NEAR(m.restitution, ref.restitution, 1e-3 * ref.restitution);
    EXPECT_NEAR(m.force_duration, ref.force_duration, 1e-3 * ref.force_duration);
    EXPECT_NEAR(m.overlap_duration, ref.overlap_duration, 1e-3 * ref.overlap_duration);
    // docs/MODEL.md §3 quotes the time during which the force acts.
    EXPECT_NEAR(m.restitution, c.notes_restitution, 0.05 * c.notes_restitution);
    EXPECT_NEAR(m.force_duration, c.notes_duration, 0.05 * c.notes_duration);
    std::printf("[ measured ] m_eff %.2f kg, v %.2f m/s: e %.4f (closed form %.4f), force %.4f s "
                "(%.4f), overlap %.4f s (%.4f)\n",
                c.effective_mass, speed, m.restitution, ref.restitution, m.force_duration,
                ref.force_duration, m.overlap_duration, ref.overlap_duration);
  }
}

INSTANTIATE_TEST_SUITE_P(NotesScales, HeadOnImpact,
                         ::testing::Values(HeadOnCase{"target_on_fixed_tip", 3.55, 0.19, 0.85},
                                           HeadOnCase{"effective_1kg", 1.0, 0.10, 0.74},
                                           HeadOnCase{"effective_0_6kg", 0.6, 0.075, 0.69}),
                         [](const auto& info) { return std::string(info.param.name); });

// Literal Eq. (3) pulls the bodies together while they separate: less rebound than clamped.
TEST(HeadOnImpact, LiteralLawReboundsLess) {
  ContactParameters literal;
  literal.normal_law = NormalLaw::literal;
  const RigidBody fixed_tip{1.0, 1.0, true};
  const double e_literal = simulate_head_on(literal, fixed_tip, 0.1).restitution;
  const double e_clamped = simulate_head_on(ContactParameters{}, fixed_tip, 0.1).restitution;
  // Unclamped: the exponential decay over a full half-period, exp(-sigma pi / omega_d).
  const double sigma = literal.damping / (2.0 * target_mass);
  const double omega_d = std::sqrt(literal.stiffness / target_mass - sigma * sigma);
  const double e_reference = std::exp(-sigma * std::numbers::pi / omega_d);
  EXPECT_NEAR(e_literal, e_reference, 1e-3 * e_reference);
  EXPECT_NEAR(e_clamped, clamped_reference(literal.stiffness, literal.damping, target_mass).restitution, 1e-3);
  EXPECT_LT(e_literal, e_clamped - 0.003);  // 0.846 against 0.851 for the target on a fixed tip
}

// Oblique impact of a spinning target with a free tip body that also spins.
struct ObliqueRun {
  PairState before;
  PairState after;
  StepIntegrals integrals;
  int contact_steps = 0;
  int slip_sign = 0;
  bool slip_reversed = false;
  double max_penetration = 0.0;
  double max_linear_momentum_error = 0.0;
  double max_angular_momentum_error = 0.0;
};

Vec2 linear_momentum(const PairState& s, const RigidBody& tip, const RigidBody& target) {
  return tip.mass * Vec2(s[3], s[4]) + target.mass * Vec2(s[9], s[10]);
}

double angular_momentum(const PairState& s, const RigidBody& tip, const RigidBody& target, const Vec2& o) {
  return tip.mass * cross(Vec2(s[0], s[1]) - o, Vec2(s[3], s[4])) + tip.inertia * s[5] +
         target.mass * cross(Vec2(s[6], s[7]) - o, Vec2(s[9], s[10])) + target.inertia * s[11];
}

ObliqueRun simulate_oblique(const ContactParameters& p, const RigidBody& tip, const RigidBody& target,
                            const Vec2& point) {
  BodyState2 tip0;
  tip0.position = {-0.2, -0.06};  // line of centres ~17 degrees off the approach direction
  tip0.velocity = {0.15, 0.01};
  tip0.angular_velocity = 0.4;
  BodyState2 target0;
  target0.velocity = {-0.02, 0.01};
  target0.angular_velocity = 3.0;  // rad/s, the paper's initial spin
  const TwoBodyRk4 pair(p, tip, target);

  ObliqueRun run;
  PairState s = test::pair_state(tip0, target0);
  run.before = s;
  const Vec2 momentum0 = linear_momentum(s, tip, target);
  const double angular0 = angular_momentum(s, tip, target, point);
  const double h = 1e-5;
  bool was_in_contact = false;
  for (int i = 0; i < 200'000; ++i) {
    s = pair.step(s, h, run.integrals);
    const ContactResult c = evaluate_tip_contact(p, test::tip_state(s), test::target_state(s));
    run.max_linear_momentum_error =
        std::max(run.max_linear_momentum_error, (linear_momentum(s, tip, target) - momentum0).norm());
    run.max_angular_momentum_error = std::max(run.max_angular_momentum_error,
                                              std::fabs(angular_momentum(s, tip, target, point) - angular0));
    if (c.in_contact) {
      ++run.contact_steps;
      run.max_penetration = std::max(run.max_penetration, c.penetration);
      const int sign = (c.slip_velocity > 0.0) - (c.slip_velocity < 0.0);
      if (run.slip_sign == 0) run.slip_sign = sign;
      if (sign != run.slip_sign) run.slip_reversed = true;
    }
    if (was_in_contact && !c.in_contact) break;
    was_in_contact = c.in_contact;
  }
  run.after = s;
  return run;
}

class ObliqueImpact : public ::testing::Test {
 protected:
  ContactParameters params;
  RigidBody tip{1.4, 0.02, false};
  RigidBody target{target_mass, target_inertia, false};
};

TEST_F(ObliqueImpact, SpinChangeIsFrictionImpulseTimesRadius) {
  const ObliqueRun run = simulate_oblique(params, tip, target, Vec2::Zero());
  ASSERT_GT(run.contact_steps, 1000) << "the bodies must actually collide";
  ASSERT_FALSE(run.slip_reversed) << "premise of the formula: sliding one way throughout";
  ASSERT_EQ(run.slip_sign, -1);  // the target's 3 rad/s dominates the slip at P
  ASSERT_GT(run.integrals.normal_impulse, 0.05);

  // Friction on the target opposes its material's slip; its moment about the centre of mass is
  // mu F_n |P - p_t| with |P - p_t| = r_t - delta/2: between r_t - delta_max/2 and r_t.
  const double target_spin_change = run.after[11] - run.before[11];
  const double friction_impulse = params.friction * run.integrals.normal_impulse;
  const double full_lever_change = friction_impulse * params.target_radius / target.inertia;
  const double lever_spread = 0.5 * run.max_penetration / params.target_radius;
  ASSERT_LT(lever_spread, 0.03);
  EXPECT_LE(target_spin_change, -full_lever_change * (1.0 - lever_spread) + 1e-9);
  EXPECT_GE(target_spin_change, -full_lever_change - 1e-9);
  EXPECT_NEAR(target_spin_change, -full_lever_change, 0.03 * full_lever_change);
  EXPECT_NEAR(target_spin_change,
              -params.friction * run.integrals.normal_impulse_target_lever / target.inertia, 1e-9);
  // The tip gets the opposite friction at P, on the other side of its centre: same sense of moment.
  const double tip_spin_change = run.after[5] - run.before[5];
  EXPECT_NEAR(tip_spin_change, -params.friction * run.integrals.normal_impulse_tip_lever / tip.inertia, 1e-9);
  EXPECT_LT(tip_spin_change, 0.0);
  std::printf("[ measured ] oblique: target spin change %.5f rad/s, mu Int(F_n) r_t / I_t %.5f, "
              "Int F_n dt %.5f N s, max delta %.2f mm\n",
              target_spin_change, full_lever_change, run.integrals.normal_impulse,
              1e3 * run.max_penetration);
}

TEST_F(ObliqueImpact, ConservesLinearAndAngularMomentum) {
  for (const Vec2& point : {Vec2(0.0, 0.0), Vec2(1.0, -2.0), Vec2(-0.3, 0.7)}) {
    const ObliqueRun run = simulate_oblique(params, tip, target, point);
    ASSERT_GT(run.contact_steps, 1000);
    // The impact exchanges momentum of order 0.2 N s: the errors below are small against that.
    const double exchanged =
        tip.mass * (Vec2(run.after[3], run.after[4]) - Vec2(run.before[3], run.before[4])).norm();
    ASSERT_GT(exchanged, 0.1);
    EXPECT_LT(run.max_linear_momentum_error, 1e-13);
    EXPECT_LT(run.max_angular_momentum_error, 1e-12);
    std::printf("[ measured ] about (%.1f, %.1f): max |dP| %.2e N s, max |dL| %.2e N m s\n", point.x(),
                point.y(), run.max_linear_momentum_error, run.max_angular_momentum_error);
  }
}

}  // namespace
}  // namespace dualcap::contact
