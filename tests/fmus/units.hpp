// The three packaged units and input scripts that drive each of them through a lively run.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "state_checks.hpp"

namespace dualcap::test {

struct UnitCase {
  std::string name;
  std::string fmu;
  InputScript script;  // inputs of step k
};

inline const std::vector<UnitCase>& unit_cases() {
  static const std::vector<UnitCase> cases{
      {"DualArmPlant", DUALCAP_PLANT_FMU,
       [](Slave& s, int k) {
         s.set("arm1.tau[1]", 0.02 * std::sin(0.05 * k));
         s.set("arm2.tau[2]", -0.01 * std::cos(0.03 * k));
         s.set("tip1.fx", k % 40 < 10 ? -0.5 : 0.0);
         s.set("target.fx", k % 40 < 10 ? 0.5 : 0.0);
       }},
      {"ImpactContact", DUALCAP_CONTACT_FMU,
       [](Slave& s, int k) {
         // Tip 1 moves into the spinning target and out again.
         const double x = -0.2452 + 0.1 * std::sin(0.02 * k);
         s.set("tip1.x", x);
         s.set("tip1.vx", 0.1 * 0.02 / 1e-3 * std::cos(0.02 * k));
         s.set("tip2.x", 0.21 - 0.0002 * (k % 50));
         s.set("target.omega", 3.0 - 0.001 * k);
       }},
      {"CaptureController", DUALCAP_CONTROLLER_FMU,
       [](Slave& s, int k) {
         s.set("target.vx", 0.01 * std::sin(0.01 * k));
         s.set("target.vy", 0.02);
         s.set("arm1.qd[1]", 0.01 * std::cos(0.02 * k));
         s.set_bool("contact1", k >= 20 && k < 35);
         s.set_bool("contact2", k >= 80 && k < 90);
       }},
  };
  return cases;
}

}  // namespace dualcap::test
