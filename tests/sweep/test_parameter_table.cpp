// The parameter-name table: every name sets what it says, in the unit it says; unknown names and
// values of the wrong kind are refused naming the parameter and the value.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

#include "dualcap/sweep/parameter_table.hpp"
#include "support.hpp"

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
    EXPECT_FALSE(p.description.empty()) << p.name;
    ASSERT_TRUE(p.get && p.set) << p.name;
  }
  // The names the paper's sweeps and variants use.
  for (const char* name : {"controller.control.tracking_angle", "controller.control.speed_ratio", "V_h",
                           "contact.contact.stiffness", "contact.contact.damping", "contact.contact.friction",
                           "plant.target.mass", "plant.target.inertia", "plant.init.target.omega", "plant.init.target.vx",
                           "plant.init.target.vy", "run.step", "run.end_time", "both_arms.link3.com_ratio",
                           "controller.control.confluence_offset", "contact.contact.normal_law"}) {
    EXPECT_TRUE(names.contains(name)) << name;
  }
}

TEST(ParameterTable, EachSetterChangesWhatItsGetterReadsAndNothingElseItNames) {
  // For every parameter: set a value distinct from its default, read all parameters back, and
  // only that one (or, for an alias, the rows it expands to and the other aliases over them)
  // has changed.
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
      const auto expands_to = [](const Parameter& alias, const Parameter& row) {
        return alias.scope == Scope::alias &&
               std::find(alias.writes.begin(), alias.writes.end(), row.name) != alias.writes.end();
      };
      if (expands_to(p, other) || expands_to(other, p)) continue;
      EXPECT_EQ(other.get(spec), other.get(defaults)) << "setting " << p.name << " changed " << other.name;
    }
  }
}

TEST(ParameterTable, SettersReachTheScenarioFieldsInTheirUnits) {
  const RunSpec spec = with({"controller.control.tracking_angle=80", "controller.control.speed_ratio=13", "V_h=0.1",
                             "contact.contact.stiffness=1200", "contact.contact.friction=0.3", "plant.init.target.omega=-2",
                             "plant.init.target.vx=0.01", "run.end_time=12", "run.step=0.0005",
                             "contact.contact.normal_law=1"});
  EXPECT_NEAR(support::scenario_of(spec).control.tracking.tracking_angle, 80.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(support::scenario_of(spec).control.tracking.speed_ratio, 13.0);
  EXPECT_EQ(support::scenario_of(spec).control.approach_speed, 0.1);
  EXPECT_EQ(support::scenario_of(spec).initial.approach_speed, 0.1);  // V_h: both the plant's and the controller's
  EXPECT_EQ(support::scenario_of(spec).contact.stiffness, 1200.0);
  EXPECT_EQ(support::scenario_of(spec).contact.friction, 0.3);
  EXPECT_EQ(support::scenario_of(spec).initial.target_spin, -2.0);
  EXPECT_EQ(support::scenario_of(spec).initial.target_velocity.x(), 0.01);
  EXPECT_EQ(spec.options.rules.end_time, 12.0);
  EXPECT_EQ(spec.communication_step, 0.0005);
  EXPECT_EQ(support::scenario_of(spec).contact.normal_law, contact::NormalLaw::literal);
  // The initial state follows V_h: hand 1 starts at +V_h along x.
  EXPECT_NO_THROW(spec.validate());
}

TEST(ParameterTable, RadiiKeepTheContactAndTheTrackingConsistent) {
  const RunSpec spec = with({"plant.target.radius=0.12", "plant.tip.radius=0.08"});
  EXPECT_EQ(support::scenario_of(spec).plant.target.radius, 0.12);
  EXPECT_EQ(support::scenario_of(spec).contact.target_radius, 0.12);
  EXPECT_EQ(support::scenario_of(spec).control.tracking.target_radius, 0.12);
  EXPECT_EQ(support::scenario_of(spec).contact.tip_radius, 0.08);
  EXPECT_NO_THROW(spec.validate());  // validate() refuses radii that differ between the units
}

TEST(ParameterTable, BothArmsRowsMoveTheMirrorImagesTogether) {
  const RunSpec spec = with({"both_arms.link3.com_ratio=0.7", "plant.arm2.link1.mass=0.6"});
  EXPECT_EQ(support::scenario_of(spec).plant.arms[0].links[2].com_ratio, 0.7);
  EXPECT_EQ(support::scenario_of(spec).plant.arms[1].links[2].com_ratio, 0.7);
  EXPECT_EQ(support::scenario_of(spec).plant.arms[1].links[0].mass, 0.6);
  EXPECT_EQ(support::scenario_of(spec).plant.arms[0].links[0].mass, support::scenario_of(RunSpec{}).plant.arms[0].links[0].mass);
}

TEST(ParameterTable, UnknownNamesAreRefusedWithTheList) {
  const std::string message = error_of([] { (void)parse_assignment("springiness=900"); });
  EXPECT_NE(message.find("unknown parameter \"springiness\" (known: "), std::string::npos) << message;
  for (const Parameter& p : parameter_table().parameters()) EXPECT_NE(message.find(p.name), std::string::npos) << p.name;
}

TEST(ParameterTable, ValuesOfTheWrongKindAreRefusedNamingParameterAndValue) {
  EXPECT_EQ(error_of([] { (void)parse_assignment("contact.contact.stiffness=abc"); }), "contact.contact.stiffness: \"abc\" is not a number");
  EXPECT_EQ(error_of([] { (void)parse_assignment("contact.contact.stiffness=9e2x"); }), "contact.contact.stiffness: \"9e2x\" is not a number");
  EXPECT_EQ(error_of([] { (void)parse_assignment("contact.contact.stiffness="); }), "contact.contact.stiffness: \"\" is not a number");
  EXPECT_EQ(error_of([] { (void)parse_assignment("contact.contact.stiffness=inf"); }), "contact.contact.stiffness: inf is not a finite number");
  EXPECT_EQ(error_of([] { (void)parse_assignment("plant.solver.method=0.5"); }), "plant.solver.method: 0.5 is not a whole number");
  EXPECT_EQ(error_of([] { (void)with({"contact.contact.normal_law=2"}); }),
            "contact.contact.normal_law must be in 0 .. 1 (got 2)");
  EXPECT_EQ(error_of([] { (void)parse_assignment("stiffness"); }), "\"stiffness\" is not NAME=VALUE");
  EXPECT_EQ(error_of([] { (void)with({"plant.solver.method=7"}); }), "plant.solver.method must be in 0 .. 2 (got 7)");
  // Kinds that parse: integers, reals with exponents and spaces.
  EXPECT_EQ(parse_assignment("plant.solver.method=1").value, 1.0);
  EXPECT_EQ(parse_assignment("contact.contact.stiffness = 1.5e3").value, 1500.0);
}

TEST(ParameterTable, OutOfRangeValuesPassTheTableAndAreRefusedByTheUnitsChecksUnderTheirName) {
  // The table checks kinds; ranges are the units' own validate(), whose refusal is named by the
  // parameter (the library's own spelling of the field is the table row's library_field).
  EXPECT_EQ(error_of([] { with({"contact.contact.stiffness=-1"}).validate(); }),
            "contact.contact.stiffness must be finite and >= 0 (got -1)");
  EXPECT_EQ(error_of([] { with({"controller.capture.squeeze_speed=-0.5"}).validate(); }),
            "controller.capture.squeeze_speed must be finite and >= 0 (got -0.5)");
  EXPECT_EQ(error_of([] { with({"plant.arm2.link3.mass=0"}).validate(); }),
            "plant.arm2.link3.mass must be finite and > 0 (got 0)");
  EXPECT_EQ(error_of([] { with({"plant.init.target.omega=inf"}).validate(); }).substr(0, 24),
            "plant.init.target.omega:");  // the table refuses what is not finite before the units
}

TEST(ParameterTable, ACopyThatDiffersFromWhatItCopiesIsRefusedInProcess) {
  // The FMUs would each take their own value; the in-process engine keeps one.
  RunSpec spec;
  for (direct::Setting& s : spec.settings) {
    if (s.name == "contact.tip.radius") s.value = 0.08;
  }
  EXPECT_EQ(error_of([&] { (void)support::scenario_of(spec); }),
            "contact.tip.radius = 0.08 differs from plant.tip.radius = 0.1: the units share one value of it");
}

TEST(ParameterTable, ListingShowsEveryNameWithItsDefault) {
  const std::string listing = parameter_table().listing(RunSpec{});
  for (const Parameter& p : parameter_table().parameters()) EXPECT_NE(listing.find(p.name + " "), std::string::npos) << p.name;
  EXPECT_NE(listing.find("contact.contact.stiffness                    N/m        real     900"), std::string::npos) << listing;
  // Mirrors and aliases show what they set.
  EXPECT_NE(listing.find("also sets: contact.base.width controller.base.width"), std::string::npos) << listing;
  EXPECT_NE(listing.find("alias of: plant.init.approach_speed controller.control.approach_speed"), std::string::npos)
      << listing;
}

TEST(ParameterTable, AMirrorNameIsTheSameRowAsThePlantName) {
  // The robot's geometry is declared by plant and controller, the radii by all three units under
  // one variable name: any of the names sets the one value.
  EXPECT_EQ(&parameter_table().at("controller.arm1.link3.length"), &parameter_table().at("plant.arm1.link3.length"));
  EXPECT_EQ(&parameter_table().at("contact.tip.radius"), &parameter_table().at("plant.tip.radius"));
  EXPECT_EQ(&parameter_table().at("controller.target.radius"), &parameter_table().at("plant.target.radius"));
  const RunSpec spec = with({"controller.arm2.link3.length=0.07"});
  EXPECT_EQ(support::scenario_of(spec).plant.arms[1].links[2].length, 0.07);
}

TEST(ParameterTable, AShortenedOrMistypedNameIsRefusedWithTheNameItMeans) {
  // The release before the system's names dropped the component or the group.
  EXPECT_EQ(error_of([] { (void)parse_assignment("control.tracking_angle=80"); }),
            "unknown parameter \"control.tracking_angle\": did you mean controller.control.tracking_angle? (names are "
            "the capture system's: dualcap sweep --list-parameters)");
  EXPECT_NE(error_of([] { (void)parse_assignment("step=1e-3"); }).find("did you mean run.step?"), std::string::npos);
  EXPECT_NE(error_of([] { (void)parse_assignment("target.mass=1"); }).find("did you mean plant.target.mass?"),
            std::string::npos);
  EXPECT_NE(error_of([] { (void)parse_assignment("plant.solver.rtoll=1e-9"); }).find("did you mean plant.solver.rtol?"),
            std::string::npos);
  // Two rows end in it (both arms): no guess, the list.
  EXPECT_NE(error_of([] { (void)parse_assignment("link1.mass=1"); }).find("(known: "), std::string::npos);
}

TEST(ParameterTable, EveryPlantInitialStateVariableHasAName) {
  // The plant FMU's whole initial state (issue: initial state as parameters), in the sweep's names.
  for (const char* name : {"plant.init.base.x", "plant.init.base.y", "plant.init.base.theta", "plant.init.base.vx",
                           "plant.init.base.vy", "plant.init.base.omega", "plant.init.arm1.q[1]", "plant.init.arm2.q[3]",
                           "plant.init.arm1.qd[2]", "plant.init.arm2.qd[3]", "plant.init.target.dx",
                           "plant.init.target.dy", "plant.init.target.theta", "plant.init.target.vx",
                           "plant.init.target.vy", "plant.init.target.omega", "plant.init.approach_speed"}) {
    EXPECT_NE(parameter_table().find(name), nullptr) << name;
  }
  const RunSpec spec = with({"plant.init.arm1.q[2]=-1.5", "plant.init.base.theta=0.1"});
  EXPECT_EQ(support::scenario_of(spec).initial.joint_angles[1], -1.5);
  EXPECT_EQ(support::scenario_of(spec).initial.base_pose[2], 0.1);
}
