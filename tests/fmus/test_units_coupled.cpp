// The three FMUs coupled the way docs/MODEL.md §6 prescribes (Gauss-Seidel: contact, controller,
// plant), by our own test importer: through the first impacts, momentum is conserved and the
// geometry is that of Table 2.
#include <gtest/gtest.h>

#include <cmath>

#include "dualcap/plant/state.hpp"
#include "importer.hpp"

namespace dualcap::test {
namespace {


void copy(const Slave& from, Slave& to, const std::string& name) { ASSERT_EQ(to.set(name, from.real(name)), fmi2OK); }

const std::vector<std::string>& body(const std::string& p) {
  static std::map<std::string, std::vector<std::string>> cache;
  auto& v = cache[p];
  if (v.empty()) v = {p + ".x", p + ".y", p + ".theta", p + ".vx", p + ".vy", p + ".omega"};
  return v;
}

TEST(CoupledUnits, GaussSeidelThroughTheFirstImpactsConservesMomentum) {
  const LoadedFmu plant_fmu(DUALCAP_PLANT_FMU), contact_fmu(DUALCAP_CONTACT_FMU),
      controller_fmu(DUALCAP_CONTROLLER_FMU);
  Slave plant(plant_fmu, "plant"), contact(contact_fmu, "contact"), controller(controller_fmu, "controller");
  plant.initialize();
  contact.initialize();
  controller.initialize();

  const double px0 = plant.real("robot.px") + plant.real("target.px");
  const double py0 = plant.real("robot.py") + plant.real("target.py");
  const double l0 = plant.real("robot.L") + plant.real("target.L");
  double max_dp = 0.0, max_dl = 0.0, max_force = 0.0, first_contact = -1.0, min_base_distance = 1e9;
  bool first = true;
  const int steps = 450;
  for (int k = 0; k < steps; ++k) {
    const double t = k * kStep;
    for (const std::string p : {"tip1", "tip2", "target"}) {
      for (const auto& n : body(p)) copy(plant, contact, n);
    }
    for (const std::string n : {"base.x", "base.y", "base.theta"}) copy(plant, contact, n);
    ASSERT_EQ(contact.step(t, kStep), fmi2OK);
    if (first) {
      // Table 2 (docs/MODEL.md §2): target 0.1265 m in front of the base face.
      EXPECT_NEAR(contact.real("base_distance"), 0.1265, 2e-4);
      first = false;
    }

    for (const auto& n : body("base")) copy(plant, controller, n);
    for (const std::string a : {"arm1", "arm2"}) {
      for (const std::string j : {"[1]", "[2]", "[3]"}) {
        copy(plant, controller, a + ".q" + j);
        copy(plant, controller, a + ".qd" + j);
      }
    }
    for (const auto& n : body("target")) copy(plant, controller, n);
    controller.set_bool("contact1", contact.boolean("contact1"));
    controller.set_bool("contact2", contact.boolean("contact2"));
    ASSERT_EQ(controller.step(t, kStep), fmi2OK);

    for (const std::string n : {"tip1.fx", "tip1.fy", "tip1.mz", "tip2.fx", "tip2.fy", "tip2.mz", "target.fx",
                                "target.fy", "target.mz"}) {
      copy(contact, plant, n);
    }
    for (const std::string a : {"arm1", "arm2"}) {
      for (const std::string j : {"[1]", "[2]", "[3]"}) copy(controller, plant, a + ".tau" + j);
    }
    ASSERT_EQ(plant.step(t, kStep), fmi2OK);

    const double f = std::max(contact.real("normal_force1"), contact.real("normal_force2"));
    max_force = std::max(max_force, f);
    if (f > 0.0 && first_contact < 0.0) first_contact = t;
    min_base_distance = std::min(min_base_distance, contact.real("base_distance"));
    const double px = plant.real("robot.px") + plant.real("target.px");
    const double py = plant.real("robot.py") + plant.real("target.py");
    const double l = plant.real("robot.L") + plant.real("target.L");
    max_dp = std::max({max_dp, std::abs(px - px0), std::abs(py - py0)});
    max_dl = std::max(max_dl, std::abs(l - l0));
  }
  std::cout << "[ coupled  ] first contact at t = " << first_contact << " s, peak normal force " << max_force
            << " N, max |dp| " << max_dp << " kg m/s, max |dL| " << max_dl << " kg m^2/s, impacts "
            << controller.integer("impacts1") << "/" << controller.integer("impacts2") << ", phase "
            << controller.integer("phase") << "\n";
  // docs/MODEL.md §2: hand 2's gap less the default start's offset, closed at V_h = 0.25 m/s
  // (sampled: within a few steps).
  EXPECT_NEAR(first_contact, (0.0452 - plant::kReadingTargetOffsetX) / 0.25, 0.01);
  EXPECT_GT(max_force, 1.0);
  // Equal and opposite forces held over the same step: linear momentum is conserved to the
  // integrator's accuracy; the held moments drift the angular momentum by O(h v F) only.
  EXPECT_LT(max_dp, 1e-8);
  EXPECT_LT(max_dl, 1e-4);
  EXPECT_GT(min_base_distance, 0.0);
}

}  // namespace
}  // namespace dualcap::test
