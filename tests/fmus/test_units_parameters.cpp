// Bad parameters are refused at fmi2ExitInitializationMode with fmi2Error and a log line that
// names the FMI variable and its value.
#include <gtest/gtest.h>

#include <cmath>

#include "units.hpp"

namespace dualcap::test {
namespace {

struct BadParameter {
  const char* fmu;
  const char* name;
  double value;
  bool integer;
  const char* expected;  // in the log line
};

void PrintTo(const BadParameter& p, std::ostream* os) { *os << p.name << " = " << p.value; }

class UnitParameters : public ::testing::TestWithParam<BadParameter> {};

TEST_P(UnitParameters, RefusedAtExitInitializationNamingTheVariable) {
  const BadParameter& p = GetParam();
  const LoadedFmu fmu(p.fmu);
  LogCapture log;
  Slave s(fmu, "u", &log);
  ASSERT_EQ(s.setup(), fmi2OK);
  ASSERT_EQ(s.enter_init(), fmi2OK);
  ASSERT_EQ(p.integer ? s.set_int(p.name, static_cast<int>(p.value)) : s.set(p.name, p.value), fmi2OK);
  EXPECT_EQ(s.exit_init(), fmi2Error);
  EXPECT_TRUE(log.contains(p.expected)) << [&] {
    std::string all;
    for (const auto& r : log.records()) all += r.message + "\n";
    return all;
  }();
  // Reset brings the start values back, and they are good.
  ASSERT_EQ(fmu.lib().Reset(s.component()), fmi2OK);
  s.initialize();
}

INSTANTIATE_TEST_SUITE_P(
    Units, UnitParameters,
    ::testing::Values(
        BadParameter{DUALCAP_PLANT_FMU, "arm2.link3.mass", -1.0, false, "invalid parameter arm2.link3.mass = -1: must be > 0"},
        BadParameter{DUALCAP_PLANT_FMU, "base.inertia", 0.0, false, "invalid parameter base.inertia = 0: must be > 0"},
        BadParameter{DUALCAP_PLANT_FMU, "arm1.link2.length", NAN, false, "invalid parameter arm1.link2.length = nan: must be finite"},
        BadParameter{DUALCAP_PLANT_FMU, "target.radius", -0.1, false, "invalid parameter target.radius = -0.1"},
        BadParameter{DUALCAP_PLANT_FMU, "tip.radius", 0.0, false, "invalid parameter tip.radius = 0"},
        BadParameter{DUALCAP_PLANT_FMU, "arm1.link3.com_ratio", 1.5, false, "invalid parameter arm1.link3.com_ratio = 1.5: is above its max"},
        BadParameter{DUALCAP_PLANT_FMU, "init.target.omega", INFINITY, false, "invalid parameter init.target.omega = inf"},
        BadParameter{DUALCAP_PLANT_FMU, "init.arm1.q[2]", NAN, false, "invalid parameter init.arm1.q[2] = nan"},
        BadParameter{DUALCAP_PLANT_FMU, "init.base.theta", -INFINITY, false, "invalid parameter init.base.theta = -inf"},
        BadParameter{DUALCAP_PLANT_FMU, "solver.method", 5, true, "invalid parameter solver.method = 5: is outside its min..max"},
        // Only the plant library knows which orders ERK offers: its message, under our name.
        BadParameter{DUALCAP_PLANT_FMU, "solver.order", 7, true, "invalid parameter solver.order = 7: order must be"},
        BadParameter{DUALCAP_CONTACT_FMU, "contact.stiffness", -900.0, false, "invalid parameter contact.stiffness = -900: must be >= 0"},
        BadParameter{DUALCAP_CONTACT_FMU, "tip.radius", 0.0, false, "invalid parameter tip.radius = 0: must be > 0"},
        BadParameter{DUALCAP_CONTACT_FMU, "target.radius", -1.0, false, "invalid parameter target.radius = -1"},
        BadParameter{DUALCAP_CONTACT_FMU, "contact.normal_law", 2, true, "invalid parameter contact.normal_law = 2"},
        BadParameter{DUALCAP_CONTACT_FMU, "base.width", NAN, false, "invalid parameter base.width = nan"},
        BadParameter{DUALCAP_CONTROLLER_FMU, "control.tracking_angle", 200.0, false, "invalid parameter control.tracking_angle = 200: is above its max"},
        BadParameter{DUALCAP_CONTROLLER_FMU, "control.speed_ratio", 0.0, false, "invalid parameter control.speed_ratio = 0: must be > 0"},
        BadParameter{DUALCAP_CONTROLLER_FMU, "base.mass", -7.695, false, "invalid parameter base.mass = -7.695"},
        BadParameter{DUALCAP_CONTROLLER_FMU, "control.contact_angle", NAN, false, "invalid parameter control.contact_angle = nan"},
        BadParameter{DUALCAP_CONTROLLER_FMU, "target.radius", 0.0, false, "invalid parameter target.radius = 0"}),
    [](const auto& info) {
      std::string n = info.param.name;
      for (char& c : n) {
        if (c == '.' || c == '[' || c == ']') c = '_';
      }
      return n + "_" + std::to_string(info.index);
    });

}  // namespace
}  // namespace dualcap::test
