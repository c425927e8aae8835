// The parameter-name table: every name sets what it says, in the unit it says; unknown names and
// values of the wrong kind are refused naming the parameter and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

#include "dualcap/sweep/parameter_table.hpp"

using namespace dualcap;
using namespace dualcap::sweep;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

RunSpec with(std::initializer_list<const char*> assignments) {
  RunSpec spec;
  for (const char* a : assignments) {
    const Assignment parsed = parse_assignment(a);
    apply(spec, std::span(&parsed, 1));
  }
  return spec;
}

}  // namespace

TEST(ParameterTable, NamesAreUniqueAndEveryRowIsComplete) {
  std::set<std::string> names;
  for (const Parameter& p : parameter_table().parameters()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_FALSE(p.unit.empty()) << p.name;
    EXPECT_FALSE(p.description.empty()) << p.name;
    ASSERT_TRUE(p.get && p.set) << p.name;
  }
  // The names the issue asks for.
  for (const char* name : {"control.tracking_angle", "control.speed_ratio", "control.approach_speed",
                           "contact.stiffness", "contact.damping", "contact.friction", "target.mass",
                           "target.inertia", "target.spin", "target.vx", "target.vy", "step", "end_time",
                           "plant.link3.com_ratio", "control.confluence_offset", "contact.clamped"}) {
    EXPECT_TRUE(names.contains(name)) << name;
  }
}

TEST(ParameterTable, EachSetterChangesWhatItsGetterReadsAndNothingElseItNames) {
  // For every parameter: set a value distinct from its default, read all parameters back, and
  // only that one (or, for the both-arms link rows, its per-arm twins) has changed.
  const RunSpec defaults;
  const auto parameters = parameter_table().parameters();
  for (const Parameter& p : parameters) {
    RunSpec spec = defaults;
    const double before = p.get(spec);
    const double value = p.kind == ValueKind::real      ? before * 1.25 + 0.01
                         : p.kind == ValueKind::boolean ? 1.0 - before
                                                        : (before == 1.0 ? 0.0 : 1.0);
    p.set(spec, value);
    EXPECT_DOUBLE_EQ(p.get(spec), value) << p.name;
    for (const Parameter& other : parameters) {
      if (&other == &p) continue;
      const bool twin = (p.name.starts_with("plant.link") && other.name.starts_with("plant.arm") &&
                         other.name.ends_with(p.name.substr(std::string("plant.").size()))) ||
                        (other.name.starts_with("plant.link") && p.name.starts_with("plant.arm1") &&
                         p.name.ends_with(other.name.substr(std::string("plant.").size())));
      if (twin) continue;
      EXPECT_EQ(other.get(spec), other.get(defaults)) << "setting " << p.name << " changed " << other.name;
    }
  }
}

TEST(ParameterTable, SettersReachTheScenarioFieldsInTheirUnits) {
  const RunSpec spec = with({"control.tracking_angle=80", "control.speed_ratio=13", "control.approach_speed=0.1",
                             "contact.stiffness=1200", "contact.friction=0.3", "target.spin=-2",
                             "target.vx=0.01", "end_time=12", "step=0.0005", "contact.clamped=false"});
  EXPECT_NEAR(spec.scenario.control.tracking.tracking_angle, 80.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(spec.scenario.control.tracking.speed_ratio, 13.0);
  EXPECT_EQ(spec.scenario.control.approach_speed, 0.1);
  EXPECT_EQ(spec.scenario.contact.stiffness, 1200.0);
  EXPECT_EQ(spec.scenario.contact.friction, 0.3);
  EXPECT_EQ(spec.scenario.target_spin, -2.0);
  EXPECT_EQ(spec.scenario.target_velocity.x(), 0.01);
  EXPECT_EQ(spec.options.rules.end_time, 12.0);
  EXPECT_EQ(spec.scenario.communication_step, 0.0005);
  EXPECT_EQ(spec.scenario.contact.normal_law, contact::NormalLaw::literal);
  // The initial state follows V_h: hand 1 starts at +V_h along x.
  EXPECT_NO_THROW(spec.validate());
}

TEST(ParameterTable, RadiiKeepTheContactAndTheTrackingConsistent) {
  const RunSpec spec = with({"target.radius=0.12", "plant.tip_radius=0.08"});
  EXPECT_EQ(spec.scenario.plant.target.radius, 0.12);
  EXPECT_EQ(spec.scenario.contact.target_radius, 0.12);
  EXPECT_EQ(spec.scenario.control.tracking.target_radius, 0.12);
  EXPECT_EQ(spec.scenario.contact.tip_radius, 0.08);
  EXPECT_NO_THROW(spec.validate());  // validate() refuses radii that differ between the units
}

TEST(ParameterTable, BothArmsRowsMoveTheMirrorImagesTogether) {
  const RunSpec spec = with({"plant.link3.com_ratio=0.7", "plant.arm2.link1.mass=0.6"});
  EXPECT_EQ(spec.scenario.plant.arms[0].links[2].com_ratio, 0.7);
  EXPECT_EQ(spec.scenario.plant.arms[1].links[2].com_ratio, 0.7);
  EXPECT_EQ(spec.scenario.plant.arms[1].links[0].mass, 0.6);
  EXPECT_EQ(spec.scenario.plant.arms[0].links[0].mass, RunSpec{}.scenario.plant.arms[0].links[0].mass);
}

TEST(ParameterTable, UnknownNamesAreRefusedWithTheList) {
  const std::string message = error_of([] { (void)parse_assignment("contact.stifness=900"); });
  EXPECT_NE(message.find("unknown parameter \"contact.stifness\""), std::string::npos) << message;
  for (const Parameter& p : parameter_table().parameters()) EXPECT_NE(message.find(p.name), std::string::npos) << p.name;
}

TEST(ParameterTable, ValuesOfTheWrongKindAreRefusedNamingParameterAndValue) {
  EXPECT_EQ(error_of([] { (void)parse_assignment("contact.stiffness=abc"); }), "contact.stiffness: \"abc\" is not a number");
  EXPECT_EQ(error_of([] { (void)parse_assignment("contact.stiffness=9e2x"); }), "contact.stiffness: \"9e2x\" is not a number");
  EXPECT_EQ(error_of([] { (void)parse_assignment("contact.stiffness="); }), "contact.stiffness: \"\" is not a number");
  EXPECT_EQ(error_of([] { (void)parse_assignment("contact.stiffness=inf"); }), "contact.stiffness: inf is not a finite number");
  EXPECT_EQ(error_of([] { (void)parse_assignment("integrator.method=0.5"); }), "integrator.method: 0.5 is not a whole number");
  EXPECT_EQ(error_of([] { (void)parse_assignment("contact.clamped=2"); }), "contact.clamped: 2 is not a boolean (0 or 1)");
  EXPECT_EQ(error_of([] { (void)parse_assignment("stiffness"); }), "\"stiffness\" is not NAME=VALUE");
  EXPECT_EQ(error_of([] { (void)with({"integrator.method=7"}); }), "integrator.method must be 0, 1 or 2 (got 7)");
  // Kinds that parse: booleans as words, integers, reals with exponents and spaces.
  EXPECT_EQ(parse_assignment("contact.clamped = true").value, 1.0);
  EXPECT_EQ(parse_assignment("integrator.method=1").value, 1.0);
  EXPECT_EQ(parse_assignment("contact.stiffness = 1.5e3").value, 1500.0);
}

TEST(ParameterTable, OutOfRangeValuesPassTheTableAndAreRefusedByTheScenario) {
  // The table checks kinds; ranges are the units' own validate(), naming the field and value.
  const RunSpec spec = with({"contact.stiffness=-1"});
  const std::string message = error_of([&] { spec.validate(); });
  EXPECT_NE(message.find("stiffness"), std::string::npos) << message;
  EXPECT_NE(message.find("-1"), std::string::npos) << message;
}

TEST(ParameterTable, ListingShowsEveryNameWithItsDefault) {
  const std::string listing = parameter_table().listing(RunSpec{});
  for (const Parameter& p : parameter_table().parameters()) EXPECT_NE(listing.find(p.name + " "), std::string::npos) << p.name;
  EXPECT_NE(listing.find("contact.stiffness                N/m        real     900"), std::string::npos) << listing;
}
