// ImpactContact at FMU level: scripted inputs give the contact library's result for the inputs
// set before each step (sample and hold), and a head-on impact gives the forces by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dualcap/contact/base_proximity.hpp"
#include "dualcap/contact/tip_contact.hpp"
#include "importer.hpp"

namespace dualcap::test {
namespace {

using namespace dualcap::contact;

struct Scene {
  BodyState2 tip1, tip2, target;
  Vec2 base = Vec2::Zero();
  double base_theta = 0.0;
};

// A scripted scene at step k: tip 1 sweeps through the target, tip 2 grazes it, the target
// drifts and spins, the base turns.
Scene scene(int k) {
  const double t = k * kStep;
  Scene s;
  s.tip1 = {{-0.22 + 0.05 * std::sin(8 * t), 0.3365 + 0.01 * t}, 0.1 * t, {0.4 * std::cos(8 * t), 0.01}, 0.2};
  s.tip2 = {{0.199 + 0.002 * std::cos(5 * t), 0.34}, 3.14, {-0.01 * std::sin(5 * t), 0.0}, -0.1};
  s.target = {{0.001 * t, 0.3365 + 0.002 * t}, 3.0 * t, {0.001, 0.002}, 3.0};
  s.base = {0.0, -0.01 * t};
  s.base_theta = 0.05 * t;
  return s;
}

void set_body(Slave& s, const std::string& p, const BodyState2& b) {
  s.set(p + ".x", b.position.x());
  s.set(p + ".y", b.position.y());
  s.set(p + ".theta", b.angle);
  s.set(p + ".vx", b.velocity.x());
  s.set(p + ".vy", b.velocity.y());
  s.set(p + ".omega", b.angular_velocity);
}

void set_scene(Slave& s, const Scene& sc) {
  set_body(s, "tip1", sc.tip1);
  set_body(s, "tip2", sc.tip2);
  set_body(s, "target", sc.target);
  s.set("base.x", sc.base.x());
  s.set("base.y", sc.base.y());
  s.set("base.theta", sc.base_theta);
}

void expect_library_result(const Slave& s, const Scene& sc, const ContactParameters& p) {
  const ContactResult r1 = evaluate_tip_contact(p, sc.tip1, sc.target);
  const ContactResult r2 = evaluate_tip_contact(p, sc.tip2, sc.target);
  EXPECT_EQ(s.real("tip1.fx"), r1.on_tip.force.x());
  EXPECT_EQ(s.real("tip1.fy"), r1.on_tip.force.y());
  EXPECT_EQ(s.real("tip1.mz"), r1.on_tip.moment);
  EXPECT_EQ(s.real("tip2.fx"), r2.on_tip.force.x());
  EXPECT_EQ(s.real("tip2.mz"), r2.on_tip.moment);
  EXPECT_EQ(s.real("target.fx"), r1.on_target.force.x() + r2.on_target.force.x());
  EXPECT_EQ(s.real("target.fy"), r1.on_target.force.y() + r2.on_target.force.y());
  EXPECT_EQ(s.real("target.mz"), r1.on_target.moment + r2.on_target.moment);
  EXPECT_EQ(s.boolean("contact1"), r1.in_contact);
  EXPECT_EQ(s.boolean("contact2"), r2.in_contact);
  EXPECT_EQ(s.real("penetration1"), r1.penetration);
  EXPECT_EQ(s.real("normal_force1"), r1.normal_force);
  EXPECT_EQ(s.real("contact_angle2"), r2.contact_angle);
  EXPECT_EQ(s.real("slip1"), r1.slip_velocity);
  EXPECT_EQ(s.real("base_distance"),
            target_base_distance(BaseGeometry{}, sc.base, sc.base_theta, sc.target.position, 0.1));
}

TEST(ContactFmu, ScriptedInputsGiveTheLibraryResultSampledAtTheStepStart) {
  const LoadedFmu fmu(DUALCAP_CONTACT_FMU);
  Slave s(fmu, "contact");
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  set_scene(s, scene(0));
  expect_library_result(s, scene(0), ContactParameters{});  // initialization: from the inputs as set
  ASSERT_EQ(s.exit_init(), fmi2OK);
  int contacts = 0;
  for (int k = 0; k < 400; ++k) {
    set_scene(s, scene(k));
    ASSERT_EQ(s.step(k * kStep, kStep), fmi2OK);
    expect_library_result(s, scene(k), ContactParameters{});
    contacts += s.boolean("contact1") ? 1 : 0;
    // Held: inputs set now do not show until the next step samples them.
    set_scene(s, scene(k + 1000));
    EXPECT_EQ(s.real("tip1.fx"), evaluate_tip_contact({}, scene(k).tip1, scene(k).target).on_tip.force.x());
  }
  EXPECT_GT(contacts, 10);   // the script does make contact ...
  EXPECT_LT(contacts, 390);  // ... and separates again
}

TEST(ContactFmu, ParametersReachTheLibrary) {
  const LoadedFmu fmu(DUALCAP_CONTACT_FMU);
  Slave s(fmu, "contact");
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  ContactParameters p;
  p.stiffness = 1500;
  p.damping = 2;
  p.friction = 0.3;
  p.normal_law = NormalLaw::literal;
  p.friction_regularisation = 0.01;
  s.set("contact.stiffness", p.stiffness);
  s.set("contact.damping", p.damping);
  s.set("contact.friction", p.friction);
  s.set_int("contact.normal_law", 1);
  s.set("contact.friction_regularisation", p.friction_regularisation);
  ASSERT_EQ(s.exit_init(), fmi2OK);
  for (int k = 0; k < 200; ++k) {
    set_scene(s, scene(k));
    ASSERT_EQ(s.step(k * kStep, kStep), fmi2OK);
    expect_library_result(s, scene(k), p);
  }
}

TEST(ContactFmu, HeadOnImpactByHand) {
  const LoadedFmu fmu(DUALCAP_CONTACT_FMU);
  Slave s(fmu, "contact");
  s.initialize();
  // Tip 1 centre 0.19 m left of the target centre, closing at 0.1 m/s; target spinning at
  // 3 rad/s; tip 2 far away. delta = 0.1 + 0.1 - 0.19 = 0.01 m, delta_dot = 0.1 m/s.
  set_body(s, "tip1", {{-0.19, 0.0}, 0.0, {0.1, 0.0}, 0.0});
  set_body(s, "tip2", {{1.0, 0.0}, 0.0, {0.0, 0.0}, 0.0});
  set_body(s, "target", {{0.0, 0.0}, 0.0, {0.0, 0.0}, 3.0});
  ASSERT_EQ(s.step(0.0, kStep), fmi2OK);
  const double fn = 900.0 * 0.01 + 6.0 * 0.1;  // Eq. (3): 9.6 N
  EXPECT_TRUE(s.boolean("contact1"));
  EXPECT_FALSE(s.boolean("contact2"));
  EXPECT_NEAR(s.real("penetration1"), 0.01, 1e-15);
  EXPECT_NEAR(s.real("normal_force1"), fn, 1e-12);
  EXPECT_NEAR(s.real("tip1.fx"), -fn, 1e-12);   // pushes the tip back
  EXPECT_NEAR(s.real("target.fx"), fn, 1e-12);  // and the target away
  // Friction (Eqs. 5-6, 8-9 with the erratum): the target surface at the contact point moves
  // along -y (spin 3 rad/s), so friction mu F_n acts on the target along +y, on the tip along -y.
  EXPECT_NEAR(s.real("target.fy"), 0.1 * fn, 1e-12);
  EXPECT_NEAR(s.real("tip1.fy"), -0.1 * fn, 1e-12);
  // Contact point mid-overlap, x = -0.095: moments about each body's centre, equal here.
  EXPECT_NEAR(s.real("target.mz"), -0.095 * 0.1 * fn, 1e-12);
  EXPECT_NEAR(s.real("tip1.mz"), 0.095 * -0.1 * fn, 1e-12);
  EXPECT_NEAR(std::cos(s.real("contact_angle1")), -1.0, 1e-12);  // theta_p = 180 deg
  // Total momentum: forces equal and opposite, total moment about the origin zero.
  const double moment_about_origin = s.real("tip1.mz") + (-0.19) * s.real("tip1.fy") - 0.0 * s.real("tip1.fx") +
                                     s.real("target.mz");
  EXPECT_NEAR(moment_about_origin, 0.0, 1e-12);
  // Table 2: the target 0.1265 m in front of the base face (docs/MODEL.md §2).
  set_body(s, "target", {{0.0, 0.3365}, 0.0, {0.0, 0.0}, 3.0});
  ASSERT_EQ(s.step(kStep, kStep), fmi2OK);
  EXPECT_NEAR(s.real("base_distance"), 0.3365 - 0.11 - 0.1, 1e-12);
}

TEST(ContactFmu, ContactEventsAreLogged) {
  const LoadedFmu fmu(DUALCAP_CONTACT_FMU);
  LogCapture log;
  Slave s(fmu, "contact", &log, true);
  s.initialize();
  set_body(s, "tip1", {{-0.19, 0.3365}, 0.0, {0.1, 0.0}, 0.0});
  ASSERT_EQ(s.step(0.0, kStep), fmi2OK);
  set_body(s, "tip1", {{-0.25, 0.3365}, 0.0, {-0.1, 0.0}, 0.0});
  ASSERT_EQ(s.step(kStep, kStep), fmi2OK);
  EXPECT_TRUE(log.contains("contact 1 at t = 0.000000"));
  EXPECT_TRUE(log.contains("separation 1 at t = 0.001000"));
}

}  // namespace
}  // namespace dualcap::test
