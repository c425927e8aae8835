// The toy unit's packaged description, read as an importer reads it.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "checks.hpp"
#include "importer.hpp"
#include "schema_dir.hpp"

namespace dualcap::test {
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

TEST(LayerDescription, ValidatesAgainstTheFmi2Schema) {
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  const auto xsd = schema_file("fmi2/fmi2ModelDescription.xsd");
  if (!xsd) GTEST_SKIP() << kSchemaSkipMessage;
  ASSERT_TRUE(std::filesystem::exists(*xsd)) << "DUALCAP_SCHEMA_DIR has no " << *xsd;
  const auto r = run_command("xmllint --noout --schema '" + xsd->string() + "' '" +
                             (fmu.root() / "modelDescription.xml").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(LayerDescription, ModelStructureMatchesTheCausalities) {
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  EXPECT_TRUE(model_structure_problems(fmu.md()).empty()) << join(model_structure_problems(fmu.md()));
  EXPECT_TRUE(variable_problems(fmu.md()).empty()) << join(variable_problems(fmu.md()));
  EXPECT_EQ(fmu.md().outputs.size(), fmu.md().with_causality("output").size());
}

TEST(LayerDescription, OutputDependenciesAreTheDeclaredInputs) {
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  const auto& md = fmu.md();
  for (const auto& u : md.outputs) {
    const auto& v = md.variables[u.index - 1];
    ASSERT_TRUE(u.dependencies.has_value()) << v.name;  // always declared, even when empty
    std::vector<std::size_t> expected;
    if (v.name == "sampled_force") {
      expected = {md.var("force").index, md.var("force_scale").index, md.var("hold").index};
      std::sort(expected.begin(), expected.end());
    }
    EXPECT_EQ(*u.dependencies, expected) << v.name;
  }
  // Initialization: outputs follow the parameters (initial="exact") and their inputs.
  for (const auto& u : md.initial_unknowns) {
    ASSERT_TRUE(u.dependencies.has_value());
    const auto& deps = *u.dependencies;
    EXPECT_NE(std::find(deps.begin(), deps.end(), md.var("init.x").index), deps.end());
  }
}

TEST(LayerDescription, CapabilitiesAndCategories) {
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  const auto& md = fmu.md();
  EXPECT_EQ(md.fmi_version, "2.0");
  EXPECT_EQ(md.model_identifier, "ToyOscillator");
  EXPECT_EQ(md.naming_convention, "structured");
  EXPECT_EQ(md.cosimulation.at("canGetAndSetFMUstate"), "true");
  EXPECT_EQ(md.cosimulation.at("canSerializeFMUstate"), "true");
  EXPECT_EQ(md.cosimulation.at("canHandleVariableCommunicationStepSize"), "true");
  EXPECT_EQ(md.cosimulation.at("canInterpolateInputs"), "false");
  EXPECT_EQ(md.cosimulation.at("maxOutputDerivativeOrder"), "0");
  for (const char* c : {"logEvents", "logStatusWarning", "logStatusError", "logStatusFatal", "logAll"}) {
    EXPECT_NE(std::find(md.log_categories.begin(), md.log_categories.end(), c), md.log_categories.end()) << c;
  }
  EXPECT_DOUBLE_EQ(md.default_experiment.at("stepSize"), 0.01);
  // Units are declared exactly when used.
  for (const char* u : {"kg", "N/m", "N.s/m", "m", "m/s", "N", "J"}) {
    EXPECT_NE(std::find(md.units.begin(), md.units.end(), u), md.units.end()) << u;
  }
  EXPECT_EQ(std::find(md.units.begin(), md.units.end(), "rad"), md.units.end());
}

TEST(LayerDescription, ArchiveHoldsDescriptionBinaryAndDocumentation) {
  auto entries = zip_entries(DUALCAP_TOY_FMU);
  std::sort(entries.begin(), entries.end());
  const std::vector<std::string> expected{"binaries/linux64/ToyOscillator.so",
                                          "documentation/index.html", "modelDescription.xml"};
  EXPECT_EQ(entries, expected);
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  std::ifstream in(fmu.root() / "documentation" / "index.html");
  std::stringstream html;
  html << in.rdbuf();
  for (const auto& v : fmu.md().variables) EXPECT_NE(html.str().find(v.name), std::string::npos) << v.name;
  EXPECT_NE(html.str().find("Runge-Kutta"), std::string::npos);  // the hand-written equations
}

TEST(LayerDescription, InstantiateRefusesAnotherGuidAndModelExchange) {
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  LogCapture log;
  std::string wrong = fmu.md().guid;
  wrong[1] = wrong[1] == '0' ? '1' : '0';
  const fmi2CallbackFunctions cb{&LogCapture::logger, nullptr, nullptr, nullptr, &log};
  EXPECT_EQ(fmu.lib().Instantiate("a", fmi2CoSimulation, wrong.c_str(), "", &cb, fmi2False, fmi2False), nullptr);
  EXPECT_TRUE(log.contains("GUID"));
  EXPECT_EQ(fmu.lib().Instantiate("b", fmi2ModelExchange, fmu.md().guid.c_str(), "", &cb, fmi2False, fmi2False),
            nullptr);
  EXPECT_TRUE(log.contains("Co-Simulation only"));
  EXPECT_EQ(fmu.lib().Instantiate("", fmi2CoSimulation, fmu.md().guid.c_str(), "", &cb, fmi2False, fmi2False),
            nullptr);
  EXPECT_EQ(fmu.lib().Instantiate("c", fmi2CoSimulation, nullptr, "", &cb, fmi2False, fmi2False), nullptr);
  fmi2Component ok = fmu.lib().Instantiate("d", fmi2CoSimulation, fmu.md().guid.c_str(), nullptr, &cb,
                                           fmi2False, fmi2False);
  EXPECT_NE(ok, nullptr);
  fmu.lib().FreeInstance(ok);
  for (const auto& r : log.records()) {
    EXPECT_EQ(r.format, "%s");
    EXPECT_EQ(r.status, fmi2Error);
    EXPECT_EQ(r.category, "logStatusError");
  }
}

TEST(LayerDescription, PlatformAndVersion) {
  const LoadedFmu fmu(DUALCAP_TOY_FMU);
  EXPECT_STREQ(fmu.lib().GetTypesPlatform(), "default");
  EXPECT_STREQ(fmu.lib().GetVersion(), "2.0");
}

}  // namespace
}  // namespace dualcap::test
