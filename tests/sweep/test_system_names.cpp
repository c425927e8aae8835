// The parameter names are the capture system's own: every settable parameter of its three units
// is a row (or a mirror of one) of the table, every system row names a variable of the system
// in its unit, and every listed name goes through a one-run sweep on both engines alike.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <type_traits>
#include <variant>
#include <vector>
#include <set>
#include <string>

#include "dualcap/direct/unit_parameters.hpp"
#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system.hpp"
#include "dualcap/sweep/direct_engine.hpp"
#include "dualcap/sweep/fmu_engine.hpp"
#include "dualcap/sweep/parameter_table.hpp"
#include "support.hpp"

using namespace dualcap;
using namespace dualcap::sweep;

namespace {

struct CaptureSystem {
  master::ssp::SystemPackage package = master::ssp::SystemPackage::open(default_capture_system());
  master::System system = master::System::load(package.structure());
};

const CaptureSystem& capture_system() {
  static const CaptureSystem loaded;
  return loaded;
}

}  // namespace

TEST(SystemNames, EveryParameterOfTheUnitsHasARow) {
  std::set<std::string> written;
  for (const Parameter& p : parameter_table().parameters()) {
    if (p.scope == Scope::system) written.insert(p.writes.begin(), p.writes.end());
  }
  const master::System& system = capture_system().system;
  int parameters = 0;
  for (const master::SystemComponent& c : system.components()) {
    for (const auto& v : c.model().variables) {
      if (v.causality != master::model::Causality::Parameter) continue;
      ++parameters;
      EXPECT_TRUE(written.contains(c.name + "." + v.name)) << c.name << "." << v.name << " has no row in the table";
    }
  }
  EXPECT_GT(parameters, 100);
  // Nothing is written twice: a mirror belongs to one row.
  std::size_t writes = 0;
  for (const Parameter& p : parameter_table().parameters()) {
    if (p.scope == Scope::system) writes += p.writes.size();
  }
  EXPECT_EQ(writes, written.size());
}

// The list the sweeps and the in-process engine use (direct::unit_parameters(), read off the
// libraries' tables) is what the FMUs declare, in order: names, kinds, units, starts and bounds.
TEST(SystemNames, TheUnitParametersAreWhatTheFmusDeclare) {
  std::vector<const direct::UnitParameter*> expected;
  for (const direct::UnitParameter& p : direct::unit_parameters()) expected.push_back(&p);
  std::size_t i = 0;
  for (const master::SystemComponent& c : capture_system().system.components()) {
    for (const auto& v : c.model().variables) {
      if (v.causality != master::model::Causality::Parameter) continue;
      ASSERT_LT(i, expected.size()) << c.name << "." << v.name << " is not a unit parameter";
      const direct::UnitParameter& p = *expected[i++];
      EXPECT_EQ(c.name + "." + v.name, p.name);
      EXPECT_EQ(v.unit, p.unit) << p.name;
      EXPECT_EQ(v.description, p.description) << p.name;
      const auto type = p.kind == direct::ParameterKind::real      ? master::model::VariableType::Real
                        : p.kind == direct::ParameterKind::integer ? master::model::VariableType::Integer
                                                                   : master::model::VariableType::Boolean;
      EXPECT_EQ(v.type, type) << p.name;
      ASSERT_TRUE(v.start.has_value()) << p.name;
      const double start = std::visit(
          [](const auto& x) -> double {
            if constexpr (std::is_arithmetic_v<std::decay_t<decltype(x)>>) return static_cast<double>(x);
            return std::nan("");
          },
          *v.start);
      EXPECT_EQ(start, p.start) << p.name;
      if (p.kind != direct::ParameterKind::boolean) {  // an FMI Boolean has no bounds
        EXPECT_EQ(v.min, std::isfinite(p.min) ? std::optional<double>(p.min) : std::nullopt) << p.name;
        EXPECT_EQ(v.max, std::isfinite(p.max) ? std::optional<double>(p.max) : std::nullopt) << p.name;
      }
    }
  }
  EXPECT_EQ(i, expected.size()) << "unit parameters the FMUs do not declare";
}

TEST(SystemNames, EverySystemRowIsAVariableInItsUnit) {
  const master::System& system = capture_system().system;
  for (const Parameter& p : parameter_table().parameters()) {
    if (p.scope == Scope::run) {
      EXPECT_TRUE(p.name.starts_with("run.")) << p.name;
      continue;
    }
    for (const std::string& name : p.writes) {
      const auto port = system.find(name);
      ASSERT_TRUE(port.has_value()) << p.name << " writes " << name << ", not a variable of the system";
      if (p.scope == Scope::system) {
        EXPECT_EQ(system.unit_of(*port), p.unit) << name;
      }
    }
    if (p.scope == Scope::system) {
      EXPECT_EQ(p.writes.front(), p.name);
    }
  }
}

TEST(SystemNames, EveryListedNameRunsOneRunAlikeOnBothEngines) {
  FmuEngine fmu(default_capture_system());
  DirectEngine direct;
  for (const Parameter& p : parameter_table().parameters()) {
    SCOPED_TRACE(p.name);
    RunSpec spec;
    spec.options.rules.end_time = 0.005;
    // By name, as --set does, with the default value (every listed name must be settable).
    char value[32];
    std::snprintf(value, sizeof value, "%.17g", p.get(spec));
    const std::string text = p.name + "=" + value;
    const Assignment a = parse_assignment(text);
    ASSERT_EQ(a.parameter, &p);
    apply(spec, std::span(&a, 1));
    if (p.name == "run.end_time") spec.options.rules.end_time = 0.005;
    const auto x = fmu.run(spec);
    const auto y = direct.run(spec);
    EXPECT_EQ(x.steps, y.steps);
    EXPECT_EQ(x.final_target_spin, y.final_target_spin);
    EXPECT_EQ(x.final_base_spin, y.final_base_spin);
  }
}

TEST(SystemNames, AValueSetByNameReachesTheFmusAsTheLibraries) {
  // Non-default values of each kind of row: a plant geometry row with mirrors, an initial
  // state, a controller and a contact parameter, an alias. Both engines see the same run.
  FmuEngine fmu(default_capture_system());
  DirectEngine direct;
  for (const char* text : {"plant.arm1.link3.length=0.07", "plant.init.target.omega=2.5", "plant.init.base.theta=0.02",
                           "controller.control.speed_ratio=3", "contact.contact.stiffness=1200", "V_h=0.3",
                           "plant.tip.radius=0.09", "controller.arm2.link1.mass=0.6"}) {
    SCOPED_TRACE(text);
    RunSpec spec;
    spec.options.rules.end_time = 0.4;
    const Assignment a = parse_assignment(text);
    apply(spec, std::span(&a, 1));
    const auto x = fmu.run(spec);
    const auto y = direct.run(spec);
    EXPECT_EQ(x.verdict.outcome, y.verdict.outcome);
    EXPECT_EQ(x.steps, y.steps);
    EXPECT_NEAR(x.final_target_spin, y.final_target_spin, 1e-12);
    EXPECT_NEAR(x.max_normal_force, y.max_normal_force, 1e-9);
  }
}
