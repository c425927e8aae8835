// The three packaged units' descriptions: schema, ModelStructure, the variables the system
// description connects, units on physical quantities.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "checks.hpp"
#include "schema_dir.hpp"
#include "units.hpp"

namespace dualcap::test {
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

std::vector<std::string> body(const std::string& p) {
  return {p + ".x", p + ".y", p + ".theta", p + ".vx", p + ".vy", p + ".omega"};
}

std::vector<std::string> indexed3(const std::string& p) { return {p + "[1]", p + "[2]", p + "[3]"}; }

void append(std::vector<std::string>& to, const std::vector<std::string>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

struct Expected {
  std::vector<std::string> inputs, outputs, parameters;
};

std::vector<std::string> robot_parameters(bool with_target_inertia) {
  std::vector<std::string> p{"base.mass", "base.inertia", "base.width", "base.depth"};
  for (const std::string arm : {"arm1", "arm2"}) {
    append(p, {arm + ".shoulder_x", arm + ".shoulder_y"});
    for (const std::string link : {".link1", ".link2", ".link3"}) {
      for (const std::string f : {".mass", ".inertia", ".length", ".com_ratio"}) p.push_back(arm + link + f);
    }
  }
  append(p, {"tip.radius", "target.radius"});
  if (with_target_inertia) append(p, {"target.mass", "target.inertia"});
  return p;
}

// The variable names the system description uses to connect the units.
Expected expected_variables(const std::string& unit) {
  Expected e;
  if (unit == "DualArmPlant") {
    append(e.inputs, indexed3("arm1.tau"));
    append(e.inputs, indexed3("arm2.tau"));
    append(e.inputs, {"tip1.fx", "tip1.fy", "tip1.mz", "tip2.fx", "tip2.fy", "tip2.mz", "target.fx",
                      "target.fy", "target.mz"});
    append(e.outputs, body("base"));
    for (const std::string a : {"arm1", "arm2"}) {
      append(e.outputs, indexed3(a + ".q"));
      append(e.outputs, indexed3(a + ".qd"));
    }
    append(e.outputs, body("tip1"));
    append(e.outputs, body("tip2"));
    append(e.outputs, body("target"));
    append(e.outputs, {"robot.px", "robot.py", "robot.L", "target.px", "target.py", "target.L",
                       "robot.energy", "target.energy"});
    e.parameters = robot_parameters(true);
    append(e.parameters, {"init.approach_speed", "init.base.x", "init.base.y", "init.base.theta", "init.base.vx",
                          "init.base.vy", "init.base.omega", "init.target.dx", "init.target.dy", "init.target.theta",
                          "init.target.vx", "init.target.vy", "init.target.omega", "solver.method", "solver.rtol",
                          "solver.atol"});
    for (const std::string a : {"init.arm1", "init.arm2"}) {
      append(e.parameters, indexed3(a + ".q"));
      append(e.parameters, indexed3(a + ".qd"));
    }
  } else if (unit == "ImpactContact") {
    append(e.inputs, body("tip1"));
    append(e.inputs, body("tip2"));
    append(e.inputs, body("target"));
    append(e.inputs, {"base.x", "base.y", "base.theta"});
    append(e.outputs, {"tip1.fx", "tip1.fy", "tip1.mz", "tip2.fx", "tip2.fy", "tip2.mz", "target.fx",
                       "target.fy", "target.mz", "contact1", "contact2", "penetration1", "penetration2",
                       "normal_force1", "normal_force2", "contact_angle1", "contact_angle2", "slip1",
                       "slip2", "base_distance"});
    e.parameters = {"contact.stiffness", "contact.damping", "contact.friction", "tip.radius",
                    "target.radius", "contact.normal_law", "contact.friction_regularisation",
                    "base.width", "base.depth"};
  } else {
    append(e.inputs, body("base"));
    for (const std::string a : {"arm1", "arm2"}) {
      append(e.inputs, indexed3(a + ".q"));
      append(e.inputs, indexed3(a + ".qd"));
    }
    append(e.inputs, body("target"));
    append(e.inputs, {"contact1", "contact2"});
    append(e.outputs, indexed3("arm1.tau"));
    append(e.outputs, indexed3("arm2.tau"));
    append(e.outputs, {"phase", "tracking_arm", "impacts1", "impacts2", "captured", "manipulability1",
                       "manipulability2", "confluence.x", "confluence.y", "hand1.vx_cmd", "hand1.vy_cmd",
                       "hand2.vx_cmd", "hand2.vy_cmd"});
    e.parameters = {"control.tracking_angle", "control.speed_ratio", "control.contact_angle",
                    "control.approach_speed", "control.confluence_offset", "control.joint_rate_gain",
                    "control.max_joint_torque", "control.singularity_damping",
                    "control.manipulability_threshold"};
    append(e.parameters, robot_parameters(false));
  }
  return e;
}

class UnitDescription : public ::testing::TestWithParam<UnitCase> {};

TEST_P(UnitDescription, ValidatesAgainstTheFmi2Schema) {
  const LoadedFmu fmu(GetParam().fmu);
  const auto xsd = schema_file("fmi2/fmi2ModelDescription.xsd");
  if (!xsd) GTEST_SKIP() << kSchemaSkipMessage;
  ASSERT_TRUE(std::filesystem::exists(*xsd)) << "DUALCAP_SCHEMA_DIR has no " << *xsd;
  const auto r = run_command("xmllint --noout --schema '" + xsd->string() + "' '" +
                             (fmu.root() / "modelDescription.xml").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_P(UnitDescription, ModelStructureAndVariablesFollowTheRules) {
  const LoadedFmu fmu(GetParam().fmu);
  EXPECT_TRUE(model_structure_problems(fmu.md()).empty()) << join(model_structure_problems(fmu.md()));
  EXPECT_TRUE(variable_problems(fmu.md()).empty()) << join(variable_problems(fmu.md()));
  const auto& md = fmu.md();
  std::cout << "[ count    ] " << GetParam().name << ": " << md.variables.size() << " variables ("
            << md.with_causality("parameter").size() << " parameters, " << md.with_causality("input").size()
            << " inputs, " << md.with_causality("output").size() << " outputs)\n";
}

TEST_P(UnitDescription, DeclaresTheVariablesTheSystemConnects) {
  const LoadedFmu fmu(GetParam().fmu);
  const auto& md = fmu.md();
  const Expected e = expected_variables(GetParam().name);
  for (const auto& n : e.inputs) EXPECT_EQ(md.var(n).causality, "input") << n;
  for (const auto& n : e.outputs) EXPECT_EQ(md.var(n).causality, "output") << n;
  for (const auto& n : e.parameters) {
    EXPECT_EQ(md.var(n).causality, "parameter") << n;
    EXPECT_EQ(md.var(n).variability, "fixed") << n;
  }
  // Every input is one the issue names: nothing for the master to guess.
  EXPECT_EQ(md.with_causality("input").size(), e.inputs.size());
  for (const std::string n : {"contact1", "contact2", "captured"}) {
    if (md.variables.end() != std::find_if(md.variables.begin(), md.variables.end(),
                                           [&](const auto& v) { return v.name == n; })) {
      EXPECT_EQ(md.var(n).type, "Boolean") << n;
    }
  }
  for (const std::string n : {"phase", "tracking_arm", "impacts1", "impacts2", "solver.method", "contact.normal_law"}) {
    if (std::find_if(md.variables.begin(), md.variables.end(), [&](const auto& v) { return v.name == n; }) !=
        md.variables.end()) {
      EXPECT_EQ(md.var(n).type, "Integer") << n;
    }
  }
}

TEST_P(UnitDescription, OutputDependenciesSayWhoMustStepFirst) {
  const LoadedFmu fmu(GetParam().fmu);
  const auto& md = fmu.md();
  const bool plant = GetParam().name == "DualArmPlant";
  for (const auto& u : md.outputs) {
    const auto& v = md.variables[u.index - 1];
    ASSERT_TRUE(u.dependencies.has_value()) << v.name;
    // The plant's outputs are states (no feedthrough); contact and controller sample inputs.
    EXPECT_EQ(u.dependencies->empty(), plant) << v.name;
    EXPECT_EQ(v.variability, plant || v.type != "Real" ? v.variability : std::string("discrete")) << v.name;
  }
  if (GetParam().name == "ImpactContact") {
    // Contact 1 depends on tip 1 and the target, not on tip 2.
    const auto& u = md.outputs[0];
    ASSERT_EQ(md.variables[u.index - 1].name, "tip1.fx");
    const auto& d = *u.dependencies;
    EXPECT_NE(std::find(d.begin(), d.end(), md.var("tip1.x").index), d.end());
    EXPECT_NE(std::find(d.begin(), d.end(), md.var("target.omega").index), d.end());
    EXPECT_EQ(std::find(d.begin(), d.end(), md.var("tip2.x").index), d.end());
  }
}

TEST_P(UnitDescription, PhysicalQuantitiesHaveUnits) {
  const LoadedFmu fmu(GetParam().fmu);
  const std::set<std::string> dimensionless{"contact.friction", "control.speed_ratio", "solver.rtol", "solver.atol"};
  for (const auto& v : fmu.md().variables) {
    if (v.type != "Real" || dimensionless.count(v.name) || v.name.ends_with(".com_ratio")) continue;
    EXPECT_FALSE(v.unit.empty()) << v.name;
  }
  if (GetParam().name == "CaptureController") {
    EXPECT_EQ(fmu.md().var("control.tracking_angle").unit, "deg");
    EXPECT_EQ(*fmu.md().var("control.tracking_angle").start, "65");
  }
}

TEST_P(UnitDescription, ArchiveAndDocumentation) {
  auto entries = zip_entries(GetParam().fmu);
  std::sort(entries.begin(), entries.end());
  const std::vector<std::string> expected{"binaries/linux64/" + GetParam().name + ".so",
                                          "documentation/index.html", "modelDescription.xml"};
  EXPECT_EQ(entries, expected);
  const LoadedFmu fmu(GetParam().fmu);
  EXPECT_EQ(fmu.md().model_identifier, GetParam().name);
  std::ifstream in(fmu.root() / "documentation" / "index.html");
  std::stringstream html;
  html << in.rdbuf();
  for (const auto& v : fmu.md().variables) EXPECT_NE(html.str().find(v.name), std::string::npos) << v.name;
  EXPECT_NE(html.str().find("Eq."), std::string::npos);
}

TEST_P(UnitDescription, WrongGuidIsRefused) {
  const LoadedFmu fmu(GetParam().fmu);
  LogCapture log;
  std::string wrong = fmu.md().guid;
  wrong[2] = wrong[2] == 'a' ? 'b' : 'a';
  const Slave refused(fmu, "x", &log, false, wrong.c_str());
  EXPECT_EQ(refused.component(), nullptr);
  EXPECT_TRUE(log.contains("does not match"));
}

INSTANTIATE_TEST_SUITE_P(Units, UnitDescription, ::testing::ValuesIn(unit_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace dualcap::test
