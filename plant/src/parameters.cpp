#include "dualcap/plant/parameters.hpp"

#include <cmath>
#include <string>

#include "dualcap/field_checks.hpp"

namespace dualcap::plant {
namespace {

using checks::reject;
using checks::require_finite;
using checks::require_positive;

LinkParameters link(double mass, double inertia, double length) {
  return {mass, inertia, length, 0.5};  // docs/MODEL.md §1.6: centres of mass at mid-length
}

}  // namespace

PlantParameters PlantParameters::paper() {
  PlantParameters p;
  p.base = {7.695, 0.09783, 0.32, 0.22};
  // Shoulders at the base's front corners (docs/MODEL.md §2).
  p.arms[0].shoulder = {-0.16, 0.11};
  p.arms[1].shoulder = {+0.16, 0.11};
  for (auto& arm : p.arms) {
    // Table 1; link 3 of arm 2 printed as 0.06109 m, mirror of arm 1 (docs/MODEL.md §1.4).
    arm.links = {link(0.570, 0.001777, 0.1910), link(0.570, 0.001777, 0.1910),
                 link(0.560, 0.006761, 0.0619)};
  }
  p.tip_radius = 0.1;                 // d = 0.2 m (Sec. 5.1)
  p.target = {3.550, 0.003583, 0.1};  // Table 1 inertia kept (docs/MODEL.md §1.5)
  return p;
}

void PlantParameters::validate() const {
  require_positive("base.mass", base.mass);
  require_positive("base.inertia", base.inertia);
  require_positive("base.width", base.width);
  require_positive("base.depth", base.depth);
  for (int k = 0; k < kArms; ++k) {
    const std::string arm = "arms[" + std::to_string(k) + "]";
    require_finite(arm + ".shoulder.x", arms[k].shoulder.x());
    require_finite(arm + ".shoulder.y", arms[k].shoulder.y());
    for (int j = 0; j < kLinksPerArm; ++j) {
      const std::string name = arm + ".links[" + std::to_string(j) + "]";
      const LinkParameters& l = arms[k].links[j];
      require_positive(name + ".mass", l.mass);
      require_positive(name + ".inertia", l.inertia);
      require_positive(name + ".length", l.length);
      if (!std::isfinite(l.com_ratio) || l.com_ratio <= 0.0 || l.com_ratio > 1.0) {
        reject(name + ".com_ratio", "finite and in (0, 1]", l.com_ratio);
      }
    }
  }
  require_positive("tip_radius", tip_radius);
  require_positive("target.mass", target.mass);
  require_positive("target.inertia", target.inertia);
  require_positive("target.radius", target.radius);
}

}  // namespace dualcap::plant
