// System::load: the description checked against the FMUs it names. Each refusal names the
// file, the line and what is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/input/setting_error.hpp"
#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system.hpp"
#include "support/expect_error.hpp"
#include "support/system_files.hpp"

namespace dualcap::master::testing {
namespace {

// Components: a, b (Feedthrough: real_in/out in V, int_in/out, real_offset) and ode
// (CoupledDahlquist: u -> x in m, parameters x0, k, c).
std::string components(const std::vector<std::string>& a_connectors, const std::vector<std::string>& ode_connectors = {},
                       const std::vector<std::string>& b_connectors = {}) {
  std::string text = "<ssd:Elements>\n";
  text += component("a", "feedthrough", connectors(a_connectors));
  text += component("b", "feedthrough", connectors(b_connectors.empty() ? a_connectors : b_connectors));
  text += component("ode", "coupled_dahlquist",
                    connectors(ode_connectors.empty() ? std::vector<std::string>{connector("u", "input"), connector("x", "output")}
                                                      : ode_connectors));
  return text + "</ssd:Elements>\n";
}

const std::vector<std::string> kFeedthroughConnectors{connector("real_in", "input"), connector("real_out", "output"),
                                                 connector("int_in", "input", "Integer"),
                                                 connector("int_out", "output", "Integer"),
                                                 connector("real_offset", "parameter")};

std::string connections(const std::vector<std::string>& list) {
  std::string text = "<ssd:Connections>\n";
  for (const auto& c : list) text += c;
  return text + "</ssd:Connections>\n";
}

class SystemLoad : public ::testing::Test {
 protected:
  SystemLoad() : folder_({"feedthrough", "coupled_dahlquist"}, "system-load") {}

  System load(const std::string& text) const {
    const auto package = ssp::SystemPackage::open(folder_.write(text));
    return System::load(package.structure());
  }
  std::string refusal(const std::string& text) const {
    return error_message<LoadError>([&] { (void)load(text); });
  }
  std::string label() const { return (folder_.path() / "SystemStructure.ssd").string(); }

  SystemFolder folder_;
};

TEST_F(SystemLoad, ResolvesCouplingsFromSourceToSinkWhicheverEndIsStart) {
  // Written end-to-start: the kinds decide the direction (SSP 1.0 section 5.3.6).
  const auto system = load(ssd(components(kFeedthroughConnectors) +
                               connections({connection("ode", "u", "a", "real_out"), connection("a", "real_in", "ode", "x")})));
  ASSERT_EQ(system.couplings().size(), 2u);
  EXPECT_EQ(system.name_of(system.couplings()[0].from), "a.real_out");
  EXPECT_EQ(system.name_of(system.couplings()[0].to), "ode.u");
  EXPECT_EQ(system.name_of(system.couplings()[1].from), "ode.x");
  EXPECT_EQ(system.name_of(system.couplings()[1].to), "a.real_in");
}

TEST_F(SystemLoad, RefusesConnectorsThatDoNotMatchTheFmu) {
  EXPECT_TRUE(contains_all(refusal(ssd(components({connector("nope", "input")}))),
                           {label() + ":10:", "connector \"nope\" of component \"a\"", "FMU \"Feedthrough\" has no such variable"}));
  EXPECT_TRUE(contains_all(refusal(ssd(components({connector("real_out", "input")}))),
                           {":10:", "kind=\"input\" but the FMU variable has causality \"output\""}));
  EXPECT_TRUE(contains_all(refusal(ssd(components({connector("real_in", "input", "Integer")}))),
                           {":10:", "type mismatch: the connector is Integer, the FMU variable is Real"}));
  EXPECT_TRUE(contains_all(
      refusal(ssd(components({connector("real_in", "input", "Real", "m")}),
                  "<ssd:Units><ssc:Unit name=\"m\"><ssc:BaseUnit m=\"1\"/></ssc:Unit></ssd:Units>\n")),
      {":10:", "the connector is in \"m\" but the FMU variable is in \"V\"", "unit conversions are not supported"}));
}

TEST_F(SystemLoad, AcceptsOneUnitUnderAnotherName) {
  // "volt" with the base unit of the FMU's "V": the same unit, no conversion.
  const auto system = load(ssd(components({connector("real_in", "input", "Real", "volt")}),
                               "<ssd:Units><ssc:Unit name=\"volt\"><ssc:BaseUnit kg=\"1\" m=\"2\" s=\"-3\" A=\"-1\"/>"
                               "</ssc:Unit></ssd:Units>\n"));
  EXPECT_EQ(system.components().size(), 3u);
}

TEST_F(SystemLoad, RefusesConnectionsThatCannotCarryAValue) {
  const std::string parts = components(kFeedthroughConnectors);
  // Elements: lines 7..(7 + 3 components); the first connection follows ssd:Connections.
  auto refused = [&](const std::string& c) { return refusal(ssd(parts + connections({c}))); };
  EXPECT_TRUE(contains_all(refused(connection("zz", "x", "a", "real_in")), {"unknown element \"zz\""}));
  EXPECT_TRUE(contains_all(refused(connection("a", "nope", "ode", "u")),
                           {"component \"a\" has no connector \"nope\" (declare it in ssd:Connectors)"}));
  EXPECT_TRUE(contains_all(refused(connection("", "nope", "ode", "u")), {"the system has no connector \"nope\""}));
  EXPECT_TRUE(contains_all(refused(connection("a", "real_out", "ode", "x")),
                           {"connection a.real_out -> ode.x connects an output to an output"}));
  EXPECT_TRUE(contains_all(refused(connection("a", "real_in", "ode", "u")),
                           {"connection a.real_in -> ode.u connects an input to an input"}));
  EXPECT_TRUE(contains_all(refused(connection("ode", "x", "a", "real_offset")), {"connections to parameters are not supported"}));
  EXPECT_TRUE(contains_all(refused(connection("a", "int_out", "ode", "u")), {"a.int_out -> ode.u: type mismatch: Integer to Real"}));
  // A system output in metres fed from the FMU's volts.
  const std::string metres = refusal(ssd(connectors({connector("y", "output", "Real", "m")}) + parts +
                                         connections({connection("a", "real_out", "", "y")}),
                                         "<ssd:Units><ssc:Unit name=\"m\"><ssc:BaseUnit m=\"1\"/></ssc:Unit></ssd:Units>\n"));
  EXPECT_TRUE(contains_all(metres, {"a.real_out -> y: unit mismatch: \"V\" to \"m\" (unit conversions are not supported)"}));
  const std::string twice = refusal(
      ssd(parts + connections({connection("ode", "x", "a", "real_in"), connection("b", "int_out", "a", "int_in"),
                               connection("ode", "x", "b", "real_in"), connection("a", "int_out", "a", "int_in")})));
  EXPECT_TRUE(contains_all(twice, {"a.int_out -> a.int_in: a.int_in is already driven by the connection at line"}));
}

TEST_F(SystemLoad, NamesAnAlgebraicLoop) {
  const std::string text = ssd(components(kFeedthroughConnectors) +
                               connections({connection("a", "real_out", "b", "real_in"), connection("b", "real_out", "a", "real_in")}));
  const auto message = refusal(text);
  EXPECT_TRUE(contains_all(message, {"algebraic loop", "a.real_out -> b.real_in -> b.real_out -> a.real_in -> a.real_out"}))
      << message;
  // The line of the first connection of the cycle.
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find("<ssd:Connection ")), '\n');
  std::string where = std::to_string(line);  // not ":" + to_string(...): GCC 12's -Wrestrict misfires on it
  where.insert(where.begin(), ':');
  EXPECT_NE(message.find(where + ": algebraic loop"), std::string::npos) << message;
}

TEST_F(SystemLoad, ResolvesParameterBindingsAndRefusesWhatCannotBeBound) {
  const std::string parts = components(kFeedthroughConnectors);
  auto with_parameters = [&](const std::string& bindings, const std::vector<std::string>& cs = {}) {
    return ssd(bindings + parts + connections(cs.empty() ? std::vector<std::string>{connection("ode", "x", "a", "real_in")} : cs));
  };
  // Component and system level: the system's binding takes precedence (SSP 1.0 section 5.6.1).
  std::string component_level = parts;
  component_level.replace(component_level.find("<ssd:Connectors>", component_level.find("name=\"ode\"")), 0,
                          inline_reals({{"k", 5.0}, {"c", 0.5}}));
  const auto system = load(ssd(inline_reals({{"ode.k", 2.0}, {"b.real_offset", -1.0}}) + component_level));
  const auto& ode = system.components()[2];
  ASSERT_EQ(ode.start_values.size(), 2u);
  std::map<std::string, double> values;
  for (const auto& s : ode.start_values) values[ode.model().variables[s.variable].name] = std::get<double>(s.value);
  EXPECT_EQ(values.at("k"), 2.0);
  EXPECT_EQ(values.at("c"), 0.5);
  ASSERT_EQ(system.components()[1].start_values.size(), 1u);
  EXPECT_EQ(std::get<double>(system.components()[1].start_values[0].value), -1.0);

  EXPECT_TRUE(contains_all(refusal(with_parameters(inline_reals({{"ode.nope", 1.0}}))),
                           {label() + ":10:", "parameter \"ode.nope\": component \"ode\" has no variable \"nope\""}));
  EXPECT_TRUE(contains_all(refusal(with_parameters(inline_reals({{"zz.k", 1.0}}))),
                           {"parameter \"zz.k\": no component or system connector of that name"}));
  const auto prefixed = load(with_parameters(inline_reals({{"k", 7.0}}, "ode.")));  // "ode." + "k"
  ASSERT_EQ(prefixed.components()[2].start_values.size(), 1u);
  EXPECT_EQ(std::get<double>(prefixed.components()[2].start_values[0].value), 7.0);
  EXPECT_TRUE(contains_all(refusal(with_parameters(inline_reals({{"ode.x", 1.0}}))),
                           {"parameter \"ode.x\": cannot set \"x\", it is an output"}));
  EXPECT_TRUE(contains_all(refusal(with_parameters(inline_reals({{"a.real_in", 1.0}}))),
                           {"parameter \"a.real_in\": it is driven by the connection at line"}));
  std::string integer = inline_reals({{"ode.k", 1.0}});
  integer.replace(integer.find("ssv:Real"), 8, "ssv:Integer");
  EXPECT_TRUE(contains_all(refusal(with_parameters(integer)),
                           {"parameter \"ode.k\": type mismatch: the parameter set gives Integer, ode.k is Real"}));

  folder_.write(parameter_set({{"ode.k", 1.0}, {"ode.missing", 2.0}}), "params.ssv");
  EXPECT_TRUE(contains_all(
      refusal(with_parameters("<ssd:ParameterBindings><ssd:ParameterBinding source=\"params.ssv\"/></ssd:ParameterBindings>\n")),
      {(folder_.path() / "params.ssv").string() + ":5:", "parameter \"ode.missing\""}));
}

TEST_F(SystemLoad, NamesTheComponentWhoseFmuCannotBeLoaded) {
  write_text(folder_.path() / "resources" / "broken.fmu", "not a zip archive");
  const auto message = refusal(ssd("<ssd:Elements>\n" + component("bad", "broken", "") + "</ssd:Elements>\n"));
  EXPECT_TRUE(contains_all(message, {":8: component \"bad\" (source \"resources/broken.fmu\"):", "cannot open as a zip archive"}));
}

TEST(SystemStartValue, ParsesComponentVariablesAndRefusesTheRest) {
  const SystemFolder folder({"feedthrough", "coupled_dahlquist"}, "system-set");
  const auto package = ssp::SystemPackage::open(folder.write(ssd(
      components(kFeedthroughConnectors) + connections({connection("ode", "x", "a", "real_in")}) )));
  const auto system = System::load(package.structure());
  const auto k = parse_system_start_value(system, "ode.k=3.5");
  EXPECT_EQ(system.name_of(k.port), "ode.k");
  EXPECT_EQ(std::get<double>(k.value), 3.5);
  // A typed refusal of the start value, as the CLI words it with its flag.
  auto refused = [&](const char* text) -> std::string {
    try {
      (void)parse_system_start_value(system, text);
    } catch (const SettingError& e) {
      EXPECT_EQ(e.setting(), Setting::start_value) << text;
      return e.describe("--set");
    }
    ADD_FAILURE() << text << " was not refused with a SettingError";
    return {};
  };
  EXPECT_TRUE(contains_all(refused("ode.nope=1"), {"--set ode.nope: component \"ode\" (model \"CoupledDahlquist\") has no variable \"nope\""}));
  EXPECT_TRUE(contains_all(refused("zz.k=1"), {"--set zz.k: no component or system connector \"zz\""}));
  EXPECT_TRUE(contains_all(refused("ode.k=fast"), {"--set ode.k: \"fast\" is not a number (Real)"}));
  EXPECT_TRUE(contains_all(refused("ode.x=1"), {"--set ode.x: cannot set \"x\", it is an output"}));
  EXPECT_TRUE(contains_all(refused("a.real_in=1"), {"--set a.real_in: the input is driven by ode.x"}));
  EXPECT_TRUE(contains_all(refused("ode.k"), {"is not NAME=VALUE"}));
}

}  // namespace
}  // namespace dualcap::master::testing
