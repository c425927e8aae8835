#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "dualcap/plant/parameters.hpp"

namespace dualcap::plant {
namespace {

TEST(PlantParameters, PaperValuesAreTable1WithErrata) {
  const PlantParameters p = PlantParameters::paper();
  EXPECT_DOUBLE_EQ(p.base.mass, 7.695);
  EXPECT_DOUBLE_EQ(p.base.inertia, 0.09783);
  EXPECT_DOUBLE_EQ(p.base.width, 0.32);
  EXPECT_DOUBLE_EQ(p.base.depth, 0.22);
  EXPECT_EQ(p.arms[0].shoulder, Vec2(-0.16, 0.11));
  EXPECT_EQ(p.arms[1].shoulder, Vec2(0.16, 0.11));
  for (const ArmParameters& arm : p.arms) {
    for (int j = 0; j < 2; ++j) {
      EXPECT_DOUBLE_EQ(arm.links[j].mass, 0.570);
      EXPECT_DOUBLE_EQ(arm.links[j].inertia, 0.001777);
      EXPECT_DOUBLE_EQ(arm.links[j].length, 0.1910);
    }
    EXPECT_DOUBLE_EQ(arm.links[2].mass, 0.560);
    EXPECT_DOUBLE_EQ(arm.links[2].inertia, 0.006761);
    EXPECT_DOUBLE_EQ(arm.links[2].length, 0.0619);  // docs/MODEL.md §1.4: both arms
    for (const LinkParameters& link : arm.links) EXPECT_DOUBLE_EQ(link.com_ratio, 0.5);
  }
  EXPECT_DOUBLE_EQ(p.tip_radius, 0.1);
  EXPECT_DOUBLE_EQ(p.target.mass, 3.550);
  EXPECT_DOUBLE_EQ(p.target.inertia, 0.003583);  // docs/MODEL.md §1.5: the table value, not a disc
  EXPECT_DOUBLE_EQ(p.target.radius, 0.1);
  EXPECT_NO_THROW(p.validate());
}

// Applies `spoil` to a copy of the paper parameters and expects validate() to name `field`
// and quote the bad value.
void expect_rejected(const std::function<void(PlantParameters&)>& spoil, const std::string& field,
                     const std::string& value_text) {
  PlantParameters p = PlantParameters::paper();
  spoil(p);
  try {
    p.validate();
    ADD_FAILURE() << "validate() accepted a bad " << field;
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(field + " ", 0), 0u) << what;
    EXPECT_NE(what.find("(got " + value_text + ")"), std::string::npos) << what;
  }
}

TEST(PlantParameters, RejectsNonPositiveAndNonFiniteFieldsByName) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect_rejected([](PlantParameters& p) { p.base.mass = 0.0; }, "base.mass", "0");
  expect_rejected([&](PlantParameters& p) { p.base.inertia = nan; }, "base.inertia", "nan");
  expect_rejected([](PlantParameters& p) { p.base.width = -0.32; }, "base.width", "-0.32");
  expect_rejected([&](PlantParameters& p) { p.base.depth = inf; }, "base.depth", "inf");
  expect_rejected([](PlantParameters& p) { p.arms[1].links[2].mass = -1.0; },
                  "arms[1].links[2].mass", "-1");
  expect_rejected([](PlantParameters& p) { p.arms[0].links[1].inertia = 0.0; },
                  "arms[0].links[1].inertia", "0");
  expect_rejected([&](PlantParameters& p) { p.arms[1].links[0].length = nan; },
                  "arms[1].links[0].length", "nan");
  expect_rejected([&](PlantParameters& p) { p.arms[0].shoulder.y() = inf; }, "arms[0].shoulder.y",
                  "inf");
  expect_rejected([](PlantParameters& p) { p.tip_radius = 0.0; }, "tip_radius", "0");
  expect_rejected([](PlantParameters& p) { p.target.mass = -3.55; }, "target.mass", "-3.55");
  expect_rejected([&](PlantParameters& p) { p.target.inertia = -inf; }, "target.inertia", "-inf");
  expect_rejected([](PlantParameters& p) { p.target.radius = 0.0; }, "target.radius", "0");
}

TEST(PlantParameters, ComRatioMustLieInHalfOpenUnitInterval) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_rejected([](PlantParameters& p) { p.arms[0].links[2].com_ratio = 0.0; },
                  "arms[0].links[2].com_ratio", "0");
  expect_rejected([](PlantParameters& p) { p.arms[1].links[1].com_ratio = 1.25; },
                  "arms[1].links[1].com_ratio", "1.25");
  expect_rejected([&](PlantParameters& p) { p.arms[1].links[0].com_ratio = nan; },
                  "arms[1].links[0].com_ratio", "nan");
  PlantParameters edge = PlantParameters::paper();
  edge.arms[0].links[2].com_ratio = 1.0;  // centre of mass at the tip: allowed
  EXPECT_NO_THROW(edge.validate());
}

}  // namespace
}  // namespace dualcap::plant
