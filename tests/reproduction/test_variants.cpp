// The variants of a reproduction: each one's settings are real parameter assignments (a typo
// would otherwise only show when the main job runs), names are unique, the baseline comes first.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <stdexcept>

#include "dualcap/reproduction/variants.hpp"
#include "dualcap/sweep/parameter_table.hpp"

using namespace dualcap;
using namespace dualcap::reproduction;

TEST(Variants, EveryAssignmentIsAValidParameterOfTheTable) {
  const auto& variants = paper_variants();
  ASSERT_GE(variants.size(), 2u);
  EXPECT_EQ(variants.front().name, "table2");
  EXPECT_TRUE(variants.front().assignments.empty());
  std::set<std::string> names;
  for (const Variant& v : variants) {
    // A reference is a variant listed before this one.
    if (!v.reference.empty()) {
      EXPECT_TRUE(names.contains(v.reference)) << v.name << " -> " << v.reference;
    }
    EXPECT_TRUE(names.insert(v.name).second) << "repeated " << v.name;
    EXPECT_FALSE(v.cause.empty()) << v.name;
    sweep::RunSpec spec;
    EXPECT_NO_THROW(sweep::apply(spec, sweep::parse_assignments(v.assignments))) << v.name;
    EXPECT_NO_THROW(spec.validate()) << v.name;
    for (const std::string& a : v.assignments) {
      // The paper's grid varies theta_h, K_h and V_h: a variant may not fix them.
      EXPECT_FALSE(a.starts_with("controller.control.tracking_angle") || a.starts_with("controller.control.speed_ratio") ||
                   a.starts_with("V_h"))
          << v.name << ": " << a;
    }
  }
}

TEST(Variants, SelectionKeepsTheBaselineFirstAndRefusesUnknownNames) {
  EXPECT_EQ(select_variants("all").size(), paper_variants().size());
  const auto baseline = select_variants("baseline");
  ASSERT_EQ(baseline.size(), 1u);
  EXPECT_EQ(baseline[0].name, "table2");
  // only_hold is compared with earlier, which comes in before it.
  const auto chosen = select_variants("only_hold,tip_d20mm,only_hold");
  ASSERT_EQ(chosen.size(), 4u);
  EXPECT_EQ(chosen[0].name, "table2");
  EXPECT_EQ(chosen[1].name, "earlier");
  EXPECT_EQ(chosen[2].name, "only_hold");
  EXPECT_EQ(chosen[3].name, "tip_d20mm");
  try {
    (void)select_variants("target_dx_m10mm,nonsense");
    ADD_FAILURE() << "accepted an unknown variant";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"nonsense\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("target_dx_m10mm"), std::string::npos) << e.what();
  }
}

TEST(Variants, TheAblationAddsOrRemovesOneChoiceEach) {
  // only_X = earlier with X's settings dropped; without_X = X's earlier settings alone.
  const auto named = [](const std::string& name) {
    for (const Variant& v : paper_variants()) {
      if (v.name == name) return v;
    }
    throw std::invalid_argument(name);
  };
  const Variant earlier = named("earlier");
  ASSERT_EQ(ablation_choices().size(), 6u);
  for (const std::string& choice : ablation_choices()) {
    const Variant only = named("only_" + choice), without = named("without_" + choice);
    EXPECT_EQ(only.reference, "earlier");
    EXPECT_EQ(without.reference, "table2");
    EXPECT_FALSE(without.assignments.empty()) << choice;
    // earlier = only_X's settings + without_X's settings, in some order.
    EXPECT_EQ(only.assignments.size() + without.assignments.size(), earlier.assignments.size()) << choice;
    for (const std::string& a : without.assignments) {
      EXPECT_TRUE(std::find(earlier.assignments.begin(), earlier.assignments.end(), a) != earlier.assignments.end());
      EXPECT_TRUE(std::find(only.assignments.begin(), only.assignments.end(), a) == only.assignments.end()) << a;
    }
  }
}

// The probability maps' uncertainty is the example file users are pointed to, draw for draw.
TEST(Variants, TheStartUncertaintyIsTheExampleFile) {
  const auto ours = start_uncertainty();
  const auto example = sweep::read_distribution_file(DUALCAP_EXAMPLES_DIR "/start_uncertainty.dist");
  ASSERT_EQ(ours.size(), example.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    EXPECT_EQ(ours[i].parameter, example[i].parameter);
    EXPECT_EQ(ours[i].kind, example[i].kind);
    EXPECT_EQ(ours[i].a, example[i].a);
    EXPECT_EQ(ours[i].b, example[i].b);
  }
}
