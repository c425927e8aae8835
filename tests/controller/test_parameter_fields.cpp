#include <gtest/gtest.h>

#include <numbers>

#include "dualcap/controller/parameter_fields.hpp"
#include "parameter_table_checks.hpp"

using namespace dualcap;

TEST(ControllerParameterFields, TheTableReadsWritesAndIsCheckedUnderItsLibraryField) {
  dualcap::testing::expect_table_consistent(controller::controller_parameter_fields(), controller::ControllerParameters{});
}

TEST(ControllerParameterFields, AnglesAreDeclaredInDegreesAndChoicesAsWholeNumbers) {
  controller::ControllerParameters p;
  for (const auto& f : controller::controller_parameter_fields()) {
    if (f.name == "control.tracking_angle") {
      EXPECT_EQ(f.unit, "deg");
      f.set(p, 90.0);
    }
    if (f.name == "capture.rule") {
      EXPECT_EQ(f.kind, FieldKind::integer);
      f.set(p, 0.0);
    }
  }
  EXPECT_NEAR(p.tracking.tracking_angle, std::numbers::pi / 2.0, 1e-15);
  EXPECT_EQ(p.grasp.rule, controller::CaptureRule::simultaneous_touch);
}
