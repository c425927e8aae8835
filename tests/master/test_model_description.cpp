// modelDescription.xml -> typed model, and every refusal the importer promises, with its line.
#include <gtest/gtest.h>

#include <string>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/model/parse_model_description.hpp"
#include "support/expect_error.hpp"
#include "support/paths.hpp"
#include "support/text_edits.hpp"

namespace dualcap::master {
namespace {

using model::Causality;
using model::Initial;
using model::VariableType;
using model::Variability;
using testing::contains_all;
using testing::error_message;

// Line numbers matter: the refusals below check them.
const std::string kValid = R"(<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="p" valueReference="2" causality="parameter" variability="fixed"><Real start="3"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies="1"/></Outputs>
    <InitialUnknowns><Unknown index="2"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
)";

using testing::replaced;

std::string description_refusal(const std::string& xml) {
  return error_message<LoadError>([&] { (void)model::parse_model_description(xml, "md.xml"); });
}

TEST(ModelDescription, ValidFixtureParses) {
  const auto md = model::parse_model_description(kValid, "md.xml");
  ASSERT_EQ(md.variables.size(), 3u);
  EXPECT_EQ(md.find("p")->value_reference, 2u);
  EXPECT_EQ(std::get<double>(*md.find("p")->start), 3.0);
  EXPECT_EQ(md.find("y")->effective_initial(), Initial::Calculated);
  EXPECT_FALSE(md.find("u")->effective_initial().has_value());
  EXPECT_EQ(md.find("p")->effective_initial(), Initial::Exact);
  EXPECT_EQ(md.find("nope"), nullptr);
  ASSERT_EQ(md.model_structure.outputs.size(), 1u);
  EXPECT_EQ(md.model_structure.outputs[0].variable, 1u);
  ASSERT_TRUE(md.model_structure.outputs[0].dependencies.has_value());
  EXPECT_EQ(*md.model_structure.outputs[0].dependencies, std::vector<std::size_t>{0});
  EXPECT_FALSE(md.model_structure.initial_unknowns[0].dependencies.has_value());  // "depends on all"
  EXPECT_EQ(md.find("u")->line, 5);
}

TEST(ModelDescription, ReadsEveryAttributeOfTheDahlquistUnit) {
  const auto md = model::read_model_description(testing::test_fmu_source("dahlquist.xml"));
  EXPECT_EQ(md.fmi_version, "2.0");
  EXPECT_EQ(md.model_name, "Dahlquist");
  EXPECT_EQ(md.guid, "{5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151001}");
  EXPECT_EQ(md.generation_tool, "hand-written");
  EXPECT_EQ(md.variable_naming_convention, "structured");
  ASSERT_TRUE(md.co_simulation.has_value());
  EXPECT_EQ(md.co_simulation->model_identifier, "dahlquist");
  EXPECT_TRUE(md.co_simulation->can_handle_variable_communication_step_size);
  EXPECT_FALSE(md.co_simulation->can_get_and_set_fmu_state);
  EXPECT_FALSE(md.model_exchange_identifier.has_value());
  ASSERT_EQ(md.units.size(), 1u);
  EXPECT_EQ(md.units[0].name, "1/s");
  ASSERT_TRUE(md.units[0].base_unit.has_value());
  EXPECT_EQ(md.units[0].base_unit->s, -1);
  EXPECT_EQ(md.units[0].base_unit->m, 0);
  ASSERT_EQ(md.log_categories.size(), 2u);
  EXPECT_EQ(md.log_categories[0].name, "logEvents");
  EXPECT_EQ(md.default_experiment.start_time, 0.0);
  EXPECT_EQ(md.default_experiment.stop_time, 2.0);
  EXPECT_EQ(md.default_experiment.step_size, 0.01);
  EXPECT_FALSE(md.default_experiment.tolerance.has_value());
  const auto& k = *md.find("k");
  EXPECT_EQ(k.type, VariableType::Real);
  EXPECT_EQ(k.causality, Causality::Parameter);
  EXPECT_EQ(k.variability, Variability::Fixed);
  EXPECT_EQ(k.unit, "1/s");
  EXPECT_EQ(k.description, "decay rate");
  EXPECT_EQ(*md.model_structure.initial_unknowns[0].dependencies, std::vector<std::size_t>{1});
}

TEST(ModelDescription, ReadsTypesEnumerationsAndSharedValueReferencesOfTheFeedthroughUnit) {
  const auto md = model::read_model_description(testing::test_fmu_source("feedthrough.xml"));
  ASSERT_EQ(md.type_definitions.size(), 1u);
  const auto& color = md.type_definitions[0];
  EXPECT_EQ(color.type, VariableType::Enumeration);
  ASSERT_EQ(color.items.size(), 3u);
  EXPECT_EQ(color.items[2].name, "blue");
  EXPECT_EQ(color.items[2].value, 3);
  const auto& enum_in = *md.find("enum_in");
  EXPECT_EQ(enum_in.type, VariableType::Enumeration);
  EXPECT_EQ(enum_in.declared_type, "Color");
  EXPECT_EQ(std::get<std::int32_t>(*enum_in.start), 1);
  EXPECT_EQ(std::get<bool>(*md.find("bool_in")->start), false);
  EXPECT_EQ(std::get<std::string>(*md.find("string_in")->start), "");
  EXPECT_EQ(md.find("real_out")->display_unit, "mV");
  EXPECT_EQ(md.units[0].display_units.at(0).factor, 1000.0);
  EXPECT_EQ(md.units[0].base_unit->A, -1);
  // Same value reference, different types: separate spaces, not duplicates.
  EXPECT_EQ(md.find("real_in")->value_reference, md.find("int_in")->value_reference);
  EXPECT_EQ(md.find("int_in")->variability, Variability::Discrete);
  EXPECT_EQ(md.model_structure.outputs.size(), 5u);
}

TEST(ModelDescription, AcceptsAliasesWhenOnlyOneOfThemCanBeSet) {
  const auto xml = replaced(kValid, R"(<ScalarVariable name="p" valueReference="2")",
                            R"(<ScalarVariable name="y_alias" valueReference="1" causality="local"><Real/></ScalarVariable>
    <ScalarVariable name="p" valueReference="2")");
  const auto md = model::parse_model_description(xml, "md.xml");
  EXPECT_EQ(md.find("y_alias")->value_reference, md.find("y")->value_reference);
}

TEST(ModelDescription, RefusesMalformedXmlWithItsLine) {
  const auto xml = replaced(kValid, R"(<Real/></ScalarVariable>)", R"(<Real/></ScalarVariabl>)");
  EXPECT_TRUE(contains_all(description_refusal(xml), {"md.xml:6: malformed XML"}));
  EXPECT_TRUE(contains_all(description_refusal(""), {"md.xml", "malformed XML"}));
}

TEST(ModelDescription, RefusesDoctypeAndEntityDeclarations) {
  const auto doctype = replaced(kValid, "<fmiModelDescription ",
                                "<!DOCTYPE fmiModelDescription [\n<!ENTITY boom \"boom\">\n]>\n<fmiModelDescription ");
  EXPECT_TRUE(contains_all(description_refusal(doctype), {"md.xml:2: DOCTYPE declarations are not allowed"}));
  const auto entity = replaced(kValid, "<fmiModelDescription ", "<!ENTITY boom \"boom\">\n<fmiModelDescription ");
  EXPECT_TRUE(contains_all(description_refusal(entity), {"md.xml:2: ENTITY declarations are not allowed"}));
}

TEST(ModelDescription, RefusesOtherFmiVersions) {
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(fmiVersion="2.0")", R"(fmiVersion="1.0")")),
                           {"md.xml:2: fmiVersion=\"1.0\": FMI 1.0 is not supported"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(fmiVersion="2.0")", R"(fmiVersion="3.0")")),
                           {"fmiVersion=\"3.0\": FMI 3.0 is not supported"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, "<fmiModelDescription ", "<fmiModelDescriptio ")),
                           {"malformed XML"}));
}

TEST(ModelDescription, RefusesModelExchangeOnly) {
  const auto xml = replaced(kValid, R"(<CoSimulation modelIdentifier="m"/>)", R"(<ModelExchange modelIdentifier="m"/>)");
  EXPECT_TRUE(contains_all(description_refusal(xml), {"md.xml:2: no <CoSimulation> element", "Model Exchange only"}));
}

TEST(ModelDescription, RefusesAModelIdentifierThatIsNotACIdentifier) {
  const auto xml = replaced(kValid, R"(modelIdentifier="m")", R"(modelIdentifier="../../lib/evil")");
  EXPECT_TRUE(contains_all(description_refusal(xml), {"md.xml:3: modelIdentifier=\"../../lib/evil\" is not a C identifier"}));
}

TEST(ModelDescription, RefusesDuplicateNames) {
  const auto xml = replaced(kValid, R"(name="y")", R"(name="u")");
  EXPECT_TRUE(contains_all(description_refusal(xml), {"md.xml:6: duplicate variable name \"u\" (first on line 5)"}));
}

TEST(ModelDescription, RefusesTwoSettableVariablesWithOneValueReference) {
  const auto xml = replaced(kValid, R"(name="p" valueReference="2")", R"(name="p" valueReference="0")");
  EXPECT_TRUE(contains_all(description_refusal(xml), {"md.xml:7: duplicate value reference 0 of type Real",
                                          "\"u\" (line 5) and \"p\" can both be set"}));
}

TEST(ModelDescription, RefusesAStartValueOutsideItsOwnRange) {
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(<Real start="3"/>)", R"(<Real start="3" min="0" max="2"/>)")),
                           {"md.xml:7: variable \"p\": start 3 is outside its own range 0 .. 2"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(<Real start="3"/>)", R"(<Real start="3" min="4"/>)")),
                           {"md.xml:7: variable \"p\": start 3 is outside its own range 4 .. inf"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(<Real start="3"/>)", R"(<Real start="3" min="5" max="1"/>)")),
                           {"md.xml:7: variable \"p\": min 5 is above max 1"}));
  EXPECT_NO_THROW((void)model::parse_model_description(replaced(kValid, R"(<Real start="3"/>)", R"(<Real start="3" min="3" max="3"/>)"), "md.xml"));
}

TEST(ModelDescription, RefusesStartValuesThatAreMissingForbiddenOrMistyped) {
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(causality="input"><Real start="0"/>)", R"(causality="input"><Real/>)")),
                           {"md.xml:5: variable \"u\" needs a start value"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(causality="output"><Real/>)", R"(causality="output"><Real start="1"/>)")),
                           {"md.xml:6: variable \"y\" must not have a start value (initial=\"calculated\")"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(<Real start="3"/>)", R"(<Real start="three"/>)")),
                           {"md.xml:7: variable \"p\": start=\"three\" is not a valid Real"}));
}

TEST(ModelDescription, RefusesInvalidCausalityVariabilityAndInitialCombinations) {
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(causality="parameter" variability="fixed")",
                                            R"(causality="parameter" variability="continuous")")),
                           {"md.xml:7: variable \"p\": causality=\"parameter\" with variability=\"continuous\" is not allowed"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(causality="parameter" variability="fixed")",
                                            R"(causality="parameter" variability="fixed" initial="calculated")")),
                           {"initial=\"calculated\" is not allowed for causality=\"parameter\""}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(causality="input"><Real start="0"/>)",
                                            R"(causality="input" variability="continuous"><Integer start="0"/>)")),
                           {"md.xml:5: variable \"u\": only Real variables can be continuous"}));
}

TEST(ModelDescription, RefusesUnknownUnitsAndTypes) {
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(<Real start="3"/>)", R"(<Real start="3" unit="furlong"/>)")),
                           {"md.xml:7: variable \"p\": unit \"furlong\" is not defined in UnitDefinitions"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(<Real start="3"/>)", R"(<Real start="3" declaredType="T"/>)")),
                           {"md.xml:7: variable \"p\": unknown declaredType \"T\""}));
}

TEST(ModelDescription, RefusesAnIncompleteUnorderedOrOutOfRangeModelStructure) {
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(<Outputs><Unknown index="2" dependencies="1"/></Outputs>)", "")),
                           {"ModelStructure/Outputs lacks the output \"y\" (line 6)"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(<Unknown index="2" dependencies="1"/>)", R"(<Unknown index="3" dependencies="1"/>)")),
                           {"md.xml:10: ModelStructure/Outputs lists \"p\", which is not an output"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(<Unknown index="2" dependencies="1"/>)", R"(<Unknown index="9" dependencies="1"/>)")),
                           {"md.xml:10: ModelStructure/Outputs: index 9 is not a variable (1..3)"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(dependencies="1")", R"(dependencies="1 7")")),
                           {"md.xml:10: ModelStructure/Outputs: dependency \"7\" is not a variable index"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(<InitialUnknowns><Unknown index="2"/></InitialUnknowns>)", "")),
                           {"ModelStructure/InitialUnknowns lacks \"y\" (line 6)"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(<InitialUnknowns><Unknown index="2"/>)",
                                            R"(<InitialUnknowns><Unknown index="2"/><Unknown index="1"/>)")),
                           {"ModelStructure/InitialUnknowns must list each variable once, ordered by index"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(dependencies="1")", R"(dependencies="1" dependenciesKind="dependent fixed")")),
                           {"dependenciesKind must have one entry per dependency"}));
}

TEST(ModelDescription, RefusesMissingRequiredAttributes) {
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"( guid="{g}")", "")),
                           {"md.xml:2: <fmiModelDescription> lacks the required attribute guid"}));
  EXPECT_TRUE(contains_all(description_refusal(replaced(kValid, R"(name="y" valueReference="1")", R"(name="y")")),
                           {"md.xml:6: variable \"y\" lacks the required attribute valueReference"}));
}

}  // namespace
}  // namespace dualcap::master
