// Reading SystemStructure.ssd and .ssv files: the capture system's description as written, and
// every refusal of what lies outside the subset, each naming the file and the line.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/ssp/parse_system_structure.hpp"
#include "support/expect_error.hpp"
#include "support/system_files.hpp"

namespace dualcap::master::testing {
namespace {

using ssp::ConnectorKind;

ssp::SourceBase base_of(const SystemFolder& folder, bool confined = false) {
  return {folder.path(), confined, folder.path().string() + "/"};
}

// The capture system's description, with stand-ins for the FMUs (the parser only checks that
// the files exist; System::load opens them).
class CaptureDescription : public ::testing::Test {
 protected:
  CaptureDescription() : folder_({}, "capture-ssd") {
    const std::filesystem::path source = CAPTURE_SOURCE_DIR;
    for (const char* unit : {"DualArmPlant", "ImpactContact", "CaptureController"}) {
      write_text(folder_.path() / "resources" / (std::string(unit) + ".fmu"), "");
    }
    for (const char* set : {"case1.ssv", "case2.ssv", "case3.ssv"}) {
      std::filesystem::copy_file(source / "resources" / set, folder_.path() / "resources" / set);
    }
    structure_ = ssp::read_system_structure(source / "SystemStructure.ssd", "SystemStructure.ssd", base_of(folder_));
  }
  SystemFolder folder_;
  ssp::SystemStructure structure_;
};

TEST_F(CaptureDescription, HasTheThreeUnitsAndEveryConnection) {
  EXPECT_EQ(structure_.system_name, "capture");
  ASSERT_EQ(structure_.components.size(), 3u);
  EXPECT_EQ(structure_.components[0].name, "plant");
  EXPECT_EQ(structure_.components[0].source, "resources/DualArmPlant.fmu");
  EXPECT_EQ(structure_.components[1].name, "contact");
  EXPECT_EQ(structure_.components[2].name, "controller");
  // plant -> contact: 3 bodies x 6 + base pose 3; contact -> plant: 3 wrenches x 3;
  // plant -> controller: base, 2 arms, target x 6; contact -> controller: 2 flags; torques: 6.
  EXPECT_EQ(structure_.connections.size(), 21u + 9u + 24u + 2u + 6u);
  std::size_t into_plant = 0;
  for (const auto& c : structure_.connections) {
    ASSERT_TRUE(c.start.element && c.end.element);
    EXPECT_NE(*c.start.element, *c.end.element);
    EXPECT_EQ(c.start.connector, c.end.connector) << "the units name a shared signal alike";
    if (*c.end.element == "plant") ++into_plant;
  }
  EXPECT_EQ(into_plant, 15u) << "every plant input is driven: 6 torques and 3 wrenches";
  const auto& plant = structure_.components[0];
  std::size_t inputs = 0;
  for (const auto& connector : plant.connectors) inputs += connector.kind == ConnectorKind::Input;
  EXPECT_EQ(inputs, 15u);
}

TEST_F(CaptureDescription, BindsCase3AndStepsAtOneMillisecond) {
  ASSERT_EQ(structure_.bindings.size(), 1u);
  const auto& set = structure_.bindings.front().values;
  EXPECT_EQ(set.name, "case3");
  std::map<std::string, double> values;
  for (const auto& p : set.parameters) values[p.name] = std::stod(p.value);
  EXPECT_EQ(values.at("controller.control.tracking_angle"), 65.0);
  EXPECT_EQ(values.at("controller.control.speed_ratio"), 7.0);
  EXPECT_EQ(values.at("controller.control.approach_speed"), 0.25);
  EXPECT_EQ(values.at("plant.init.approach_speed"), 0.25) << "V_h is also the plant's initial approach";
  EXPECT_EQ(structure_.start_time, 0.0);
  EXPECT_EQ(structure_.stop_time, 30.0);
  EXPECT_EQ(structure_.hints.step_size, 1e-3);
  EXPECT_EQ(structure_.hints.algorithm, "gauss-seidel");
}

TEST_F(CaptureDescription, CaseFilesHoldTheTriplesOfSection6) {
  const std::vector<std::array<double, 3>> expected{{80, 13, 0.1}, {75, 1, 0.05}, {65, 7, 0.25}};
  for (int k = 1; k <= 3; ++k) {
    const auto set = ssp::read_parameter_set(std::filesystem::path(CAPTURE_SOURCE_DIR) / "resources" /
                                             ("case" + std::to_string(k) + ".ssv"));
    std::map<std::string, double> values;
    for (const auto& p : set.parameters) values[p.name] = std::stod(p.value);
    const auto& [angle, ratio, speed] = expected[static_cast<std::size_t>(k - 1)];
    EXPECT_EQ(values.at("controller.control.tracking_angle"), angle) << "case " << k;
    EXPECT_EQ(values.at("controller.control.speed_ratio"), ratio) << "case " << k;
    EXPECT_EQ(values.at("controller.control.approach_speed"), speed) << "case " << k;
    EXPECT_EQ(values.at("plant.init.approach_speed"), speed) << "case " << k;
  }
}

struct Refusal {
  const char* name;
  std::string text;
  std::vector<std::string> fragments;
};

const std::string kFeedthrough =
    component("a", "feedthrough", connectors({connector("real_in", "input"), connector("real_out", "output")}));

std::vector<Refusal> refusals() {
  return {
      {"malformed", "<ssd:SystemStructureDescription", {"test.ssd:1:", "malformed XML"}},
      {"doctype", "<?xml version=\"1.0\"?>\n<!DOCTYPE x [<!ENTITY e \"boom\">]>\n<x/>", {"test.ssd:2:", "DOCTYPE"}},
      {"not_ssd",
       "<SystemStructureDescription version=\"1.0\" name=\"x\"/>",
       {"test.ssd:1:", "is not an ssd:SystemStructureDescription"}},
      {"version",
       "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" "
       "version=\"2.0\" name=\"x\"><ssd:System name=\"s\"/></ssd:SystemStructureDescription>",
       {"test.ssd:1:", "version=\"2.0\" is not supported"}},
      {"nested_system",
       ssd("<ssd:Elements>\n<ssd:System name=\"inner\"/>\n</ssd:Elements>\n"),
       {"test.ssd:8:", "nested systems are not supported", "\"inner\""}},
      {"signal_dictionary",
       ssd("<ssd:SignalDictionaries>\n</ssd:SignalDictionaries>\n"),
       {"test.ssd:7:", "signal dictionaries are not supported"}},
      {"signal_dictionary_reference",
       ssd("<ssd:Elements>\n<ssd:SignalDictionaryReference name=\"r\" dictionary=\"d\"/>\n</ssd:Elements>\n"),
       {"test.ssd:8:", "signal dictionaries are not supported"}},
      {"unit_conversion",
       ssd("<ssd:Elements>\n" + kFeedthrough + "</ssd:Elements>\n<ssd:Connections>\n"
           "<ssd:Connection startElement=\"a\" startConnector=\"real_out\" endElement=\"a\" endConnector=\"real_in\">\n"
           "<ssc:LinearTransformation factor=\"1000\"/>\n</ssd:Connection>\n</ssd:Connections>\n"),
       {"test.ssd:17:", "factor=1000", "unit conversions and transformations are not supported"}},
      {"mapping_transformation",
       ssd("<ssd:Elements>\n" + kFeedthrough + "</ssd:Elements>\n<ssd:Connections>\n"
           "<ssd:Connection startElement=\"a\" startConnector=\"real_out\" endElement=\"a\" endConnector=\"real_in\">\n"
           "<ssc:BooleanMappingTransformation><ssc:MapEntry source=\"true\" target=\"false\"/>"
           "</ssc:BooleanMappingTransformation>\n</ssd:Connection>\n</ssd:Connections>\n"),
       {"test.ssd:17:", "mapping transformations are not supported"}},
      {"parameter_mapping",
       ssd("<ssd:ParameterBindings>\n<ssd:ParameterBinding>\n<ssd:ParameterMapping/>\n</ssd:ParameterBinding>\n"
           "</ssd:ParameterBindings>\n"),
       {"test.ssd:9:", "parameter mappings are not supported"}},
      {"duplicate_component",
       ssd("<ssd:Elements>\n" + kFeedthrough + kFeedthrough + "</ssd:Elements>\n"),
       {"test.ssd:14:", "component \"a\" is declared twice (also at line 8)"}},
      {"dotted_component",
       ssd("<ssd:Elements>\n" + component("a.b", "feedthrough", "") + "</ssd:Elements>\n"),
       {"test.ssd:8:", "\"a.b\"", "without '.'"}},
      {"missing_fmu",
       ssd("<ssd:Elements>\n" + component("a", "nothing_here", "") + "</ssd:Elements>\n"),
       {"test.ssd:8:", "component \"a\": source \"resources/nothing_here.fmu\" does not exist"}},
      {"http_source",
       ssd("<ssd:Elements>\n<ssd:Component name=\"a\" source=\"https://example.org/a.fmu\"/>\n</ssd:Elements>\n"),
       {"test.ssd:8:", "only relative paths and file: URIs"}},
      {"model_exchange",
       ssd("<ssd:Elements>\n<ssd:Component name=\"a\" source=\"resources/feedthrough.fmu\" "
           "implementation=\"ModelExchange\"/>\n</ssd:Elements>\n"),
       {"test.ssd:8:", "implementation=\"ModelExchange\" is not supported"}},
      {"inout_connector",
       ssd("<ssd:Elements>\n" + component("a", "feedthrough", connectors({connector("real_in", "inout")})) +
           "</ssd:Elements>\n"),
       {"test.ssd:10:", "kind=\"inout\" is not supported"}},
      {"duplicate_connector",
       ssd("<ssd:Elements>\n" +
           component("a", "feedthrough", connectors({connector("real_in", "input"), connector("real_in", "input")})) +
           "</ssd:Elements>\n"),
       {"test.ssd:11:", "connector \"real_in\" is declared twice (also at line 10)"}},
      {"undeclared_unit",
       ssd("<ssd:Elements>\n" + component("a", "feedthrough", connectors({connector("real_in", "input", "Real", "V")})) +
           "</ssd:Elements>\n"),
       {"test.ssd:10:", "unit \"V\" is not defined in ssd:Units"}},
      {"binary_connector",
       ssd("<ssd:Elements>\n" + component("a", "feedthrough", connectors({connector("real_in", "input", "Binary")})) +
           "</ssd:Elements>\n"),
       {"test.ssd:10:", "Binary connectors are not supported"}},
      {"bad_algorithm",
       ssd("", "<ssd:DefaultExperiment>\n<ssd:Annotations>\n<ssc:Annotation type=\"org.dualcap.cosimulation\">\n"
               "<x algorithm=\"newton\"/>\n</ssc:Annotation>\n</ssd:Annotations>\n</ssd:DefaultExperiment>\n"),
       {"test.ssd:11:", "algorithm=\"newton\" is not gauss-seidel or jacobi"}},
      {"bad_step",
       ssd("", "<ssd:DefaultExperiment>\n<ssd:Annotations>\n<ssc:Annotation type=\"org.dualcap.cosimulation\">\n"
               "<x stepSize=\"-1\"/>\n</ssc:Annotation>\n</ssd:Annotations>\n</ssd:DefaultExperiment>\n"),
       {"test.ssd:11:", "stepSize=-1 must be finite and > 0"}},
      {"binary_parameter",
       ssd("<ssd:ParameterBindings>\n<ssd:ParameterBinding>\n<ssd:ParameterValues>\n"
           "<ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>\n"
           "<ssv:Parameter name=\"a.x\"><ssv:Binary value=\"00\"/></ssv:Parameter>\n"
           "</ssv:Parameters></ssv:ParameterSet>\n</ssd:ParameterValues>\n</ssd:ParameterBinding>\n"
           "</ssd:ParameterBindings>\n"),
       {"test.ssd:11:", "Binary parameters are not supported"}},
      {"duplicate_parameter",
       ssd("<ssd:ParameterBindings>\n<ssd:ParameterBinding>\n<ssd:ParameterValues>\n"
           "<ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>\n"
           "<ssv:Parameter name=\"a.x\"><ssv:Real value=\"1\"/></ssv:Parameter>\n"
           "<ssv:Parameter name=\"a.x\"><ssv:Real value=\"2\"/></ssv:Parameter>\n"
           "</ssv:Parameters></ssv:ParameterSet>\n</ssd:ParameterValues>\n</ssd:ParameterBinding>\n"
           "</ssd:ParameterBindings>\n"),
       {"test.ssd:12:", "parameter \"a.x\" is given twice"}},
      {"missing_ssv",
       ssd("<ssd:ParameterBindings>\n<ssd:ParameterBinding source=\"resources/none.ssv\"/>\n</ssd:ParameterBindings>\n"),
       {"test.ssd:8:", "source \"resources/none.ssv\" does not exist"}},
      {"undeclared_prefix",
       ssd("<ssd:Elements>\n<dc:Component name=\"a\" source=\"x\"/>\n</ssd:Elements>\n"),
       {"test.ssd:8:", "the namespace prefix \"dc\" is not declared"}},
  };
}

TEST(SsdParser, RefusesWhatIsOutsideTheSubsetWithFileAndLine) {
  const SystemFolder folder({"feedthrough"}, "ssd-refusals");
  for (const auto& refusal : refusals()) {
    const auto message = error_message<LoadError>(
        [&] { (void)ssp::parse_system_structure(refusal.text, "test.ssd", base_of(folder)); });
    for (const auto& fragment : refusal.fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos) << refusal.name << ": \"" << message << "\" lacks \"" << fragment << "\"";
    }
  }
}

TEST(SsdParser, InsideAnArchiveSourcesMustStayBelowItsRoot) {
  const SystemFolder folder({"feedthrough"}, "ssd-confined");
  const std::string escape = ssd("<ssd:Elements>\n<ssd:Component name=\"a\" source=\"../a.fmu\"/>\n</ssd:Elements>\n");
  EXPECT_TRUE(contains_all(error_message<LoadError>([&] {
                             (void)ssp::parse_system_structure(escape, "x.ssp:SystemStructure.ssd", base_of(folder, true));
                           }),
                           {"x.ssp:SystemStructure.ssd:8:", "contains a \"..\" component", "inside an .ssp"}));
  const std::string absolute =
      ssd("<ssd:Elements>\n<ssd:Component name=\"a\" source=\"file:///tmp/a.fmu\"/>\n</ssd:Elements>\n");
  EXPECT_TRUE(contains_all(error_message<LoadError>([&] {
                             (void)ssp::parse_system_structure(absolute, "x.ssp:SystemStructure.ssd", base_of(folder, true));
                           }),
                           {"must be a relative path inside the .ssp archive"}));
  // Outside an archive a file: URI is fine, and percent escapes are decoded.
  const auto fmu = (folder.path() / "resources" / "feedthrough.fmu").string();
  const std::string uri = ssd("<ssd:Elements>\n<ssd:Component name=\"a\" source=\"file://" + fmu +
                              "\"/>\n<ssd:Component name=\"b\" source=\"resources/feed%74hrough.fmu\"/>\n</ssd:Elements>\n");
  const auto s = ssp::parse_system_structure(uri, "test.ssd", base_of(folder));
  EXPECT_EQ(s.components[0].fmu, fmu);
  EXPECT_EQ(s.components[1].fmu, folder.path() / "resources/feedthrough.fmu");
}

TEST(SsdParser, AnyPrefixForTheNamespacesAndTheSystemAsConnectionEnd) {
  const SystemFolder folder({"feedthrough"}, "ssd-prefix");
  const std::string text =
      "<SystemStructureDescription xmlns=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" "
      "xmlns:c=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" version=\"1.0\" name=\"n\">\n"
      "<System name=\"s\"><Connectors><Connector name=\"u\" kind=\"input\"><c:Real/></Connector></Connectors>\n"
      "<Elements><Component name=\"a\" source=\"resources/feedthrough.fmu\"/></Elements>\n"
      "<Connections><Connection startConnector=\"u\" endElement=\"a\" endConnector=\"real_in\"/></Connections>\n"
      "</System></SystemStructureDescription>\n";
  const auto s = ssp::parse_system_structure(text, "test.ssd", base_of(folder));
  ASSERT_EQ(s.connectors.size(), 1u);
  EXPECT_EQ(s.connectors[0].type, model::VariableType::Real);
  ASSERT_EQ(s.connections.size(), 1u);
  EXPECT_FALSE(s.connections[0].start.element.has_value());
  EXPECT_EQ(s.connections[0].end.element, "a");
  EXPECT_EQ(s.connections[0].line, 4);
}

TEST(SsvParser, ReadsEveryTypeAndRefusesUndeclaredUnits) {
  const std::string text =
      "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" "
      "xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" version=\"1.0\" name=\"p\">\n"
      "<ssv:Parameters>\n"
      "<ssv:Parameter name=\"r\"><ssv:Real value=\"1.5\" unit=\"m\"/></ssv:Parameter>\n"
      "<ssv:Parameter name=\"i\"><ssv:Integer value=\"-3\"/></ssv:Parameter>\n"
      "<ssv:Parameter name=\"b\"><ssv:Boolean value=\"true\"/></ssv:Parameter>\n"
      "<ssv:Parameter name=\"s\"><ssv:String value=\"hello\"/></ssv:Parameter>\n"
      "<ssv:Parameter name=\"e\"><ssv:Enumeration value=\"green\"/></ssv:Parameter>\n"
      "</ssv:Parameters>\n"
      "<ssv:Units><ssc:Unit name=\"m\"><ssc:BaseUnit m=\"1\"/></ssc:Unit></ssv:Units>\n"
      "</ssv:ParameterSet>\n";
  const auto set = ssp::parse_parameter_set(text, "p.ssv");
  ASSERT_EQ(set.parameters.size(), 5u);
  using model::VariableType;
  EXPECT_EQ(set.parameters[0].type, VariableType::Real);
  EXPECT_EQ(set.parameters[0].unit, "m");
  EXPECT_EQ(set.parameters[1].type, VariableType::Integer);
  EXPECT_EQ(set.parameters[2].type, VariableType::Boolean);
  EXPECT_EQ(set.parameters[3].value, "hello");
  EXPECT_EQ(set.parameters[4].type, VariableType::Enumeration);
  EXPECT_EQ(set.parameters[4].line, 7);
  ASSERT_EQ(set.units.size(), 1u);
  EXPECT_EQ(set.units[0].base.m, 1);

  std::string undeclared = text;
  undeclared.replace(undeclared.find("<ssv:Units>"), undeclared.find("</ssv:Units>") + 12 - undeclared.find("<ssv:Units>"), "");
  EXPECT_TRUE(contains_all(error_message<LoadError>([&] { (void)ssp::parse_parameter_set(undeclared, "p.ssv"); }),
                           {"p.ssv:3:", "parameter \"r\": unit \"m\" is not defined in ssv:Units"}));
}

}  // namespace
}  // namespace dualcap::master::testing
