#include <gtest/gtest.h>


#include "dualcap/plant/parameter_fields.hpp"
#include "parameter_table_checks.hpp"

using namespace dualcap;

TEST(PlantParameterFields, EveryTableReadsWritesAndIsCheckedUnderItsLibraryField) {
  dualcap::testing::expect_table_consistent(plant::robot_parameter_fields(), plant::PlantParameters::paper());
  dualcap::testing::expect_table_consistent(plant::target_inertia_fields(), plant::PlantParameters::paper());
  dualcap::testing::expect_table_consistent(plant::initial_condition_fields(), plant::default_initial_conditions());
  dualcap::testing::expect_table_consistent(plant::integrator_fields(), plant::IntegratorSettings{});
}

TEST(PlantParameterFields, TheRobotTableNamesEveryLinkOfBothArms) {
  const auto& fields = plant::robot_parameter_fields();
  // base 4, per arm 2 shoulder + 3 links x 4, tip and target radius
  EXPECT_EQ(fields.size(), 4u + 2u * (2u + 3u * 4u) + 2u);
  plant::PlantParameters p = plant::PlantParameters::paper();
  for (const auto& f : fields) {
    if (f.name == "arm2.link3.com_ratio") f.set(p, 0.7);
  }
  EXPECT_EQ(p.arms[1].links[2].com_ratio, 0.7);
  EXPECT_NE(p.arms[0].links[2].com_ratio, 0.7);
}
