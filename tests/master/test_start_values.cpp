// --set NAME=VALUE: typed, range-checked, and only for what may be set before initialization.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "dualcap/master/input/setting_error.hpp"
#include "dualcap/master/input/start_values.hpp"
#include "dualcap/master/model/parse_model_description.hpp"
#include "support/expect_error.hpp"
#include "support/paths.hpp"

namespace dualcap::master {
namespace {

using testing::contains_all;
using testing::error_message;

const model::ModelDescription& load(const char* name) {
  static std::map<std::string, model::ModelDescription> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, model::read_model_description(testing::test_fmu_source(name))).first;
  return it->second;
}

// The refusal as the CLI words it: the library's SettingError described with the flag --set.
std::string refusal(const char* model_file, const std::string& assignment) {
  try {
    (void)parse_start_value(load(model_file), assignment);
  } catch (const SettingError& e) {
    EXPECT_EQ(e.setting(), Setting::start_value);
    return e.describe("--set");
  }
  ADD_FAILURE() << assignment << " was not refused with a SettingError";
  return {};
}

TEST(StartValues, ParsesEachTypeAgainstTheModel) {
  const auto& ft = load("feedthrough.xml");
  const auto offset = parse_start_value(ft, "real_offset=-1.5e-3");
  EXPECT_EQ(ft.variables[offset.variable].name, "real_offset");
  EXPECT_EQ(std::get<double>(offset.value), -1.5e-3);
  EXPECT_EQ(std::get<std::int32_t>(parse_start_value(ft, "int_in=-42").value), -42);
  EXPECT_EQ(std::get<bool>(parse_start_value(ft, "bool_in=true").value), true);
  EXPECT_EQ(std::get<bool>(parse_start_value(ft, "bool_in=0").value), false);
  EXPECT_EQ(std::get<std::string>(parse_start_value(ft, "string_in=a=b, \"c\"").value), "a=b, \"c\"");
  EXPECT_EQ(std::get<std::int32_t>(parse_start_value(ft, "enum_in=blue").value), 3);
  EXPECT_EQ(std::get<std::int32_t>(parse_start_value(ft, "enum_in=2").value), 2);
  EXPECT_EQ(std::get<double>(parse_start_value(load("bouncing_ball.xml"), "v0=+inf").value), INFINITY);
}

TEST(StartValues, TheRefusalCarriesTheVariableAndNamesNoFlag) {
  try {
    (void)parse_start_value(load("feedthrough.xml"), "int_in=1.5");
    ADD_FAILURE() << "not refused";
  } catch (const SettingError& e) {
    EXPECT_EQ(e.subject(), "int_in");
    EXPECT_EQ(e.reason(), "\"1.5\" is not a 32-bit integer (Integer)");
    EXPECT_STREQ(e.what(), "start value int_in: \"1.5\" is not a 32-bit integer (Integer)");
  }
}

TEST(StartValues, RefusesUnknownNamesAndWhatCannotBeSet) {
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "gain=2"), {"--set gain: no variable named \"gain\" in model \"Feedthrough\""}));
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "real_out=2"), {"--set real_out: cannot set \"real_out\", it is an output"}));
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "resource_text=x"),
                           {"cannot set \"resource_text\", it is calculated by the FMU"}));
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "real_offset"), {"--set: \"real_offset\" is not NAME=VALUE"}));
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "=3"), {"is not NAME=VALUE"}));
}

TEST(StartValues, RefusesValuesOfTheWrongTypeOrRange) {
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "real_offset=abc"), {"--set real_offset: \"abc\" is not a number (Real)"}));
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "real_offset=nan"), {"\"nan\" is not a number (Real)"}));
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "int_in=1.5"), {"--set int_in: \"1.5\" is not a 32-bit integer (Integer)"}));
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "int_in=3000000000"), {"is not a 32-bit integer"}));
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "bool_in=yes"), {"--set bool_in: \"yes\" is not a Boolean"}));
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "enum_in=purple"),
                           {"is not an item of the enumeration \"Color\" (red=1, green=2, blue=3)"}));
  EXPECT_TRUE(contains_all(refusal("feedthrough.xml", "enum_in=7"), {"is not an item of the enumeration"}));
  EXPECT_TRUE(contains_all(refusal("bouncing_ball.xml", "e=1.5"), {"--set e: \"1.5\" is above the maximum 1"}));
  EXPECT_TRUE(contains_all(refusal("bouncing_ball.xml", "h0=-1"), {"--set h0: \"-1\" is below the minimum 0"}));
}

}  // namespace
}  // namespace dualcap::master
