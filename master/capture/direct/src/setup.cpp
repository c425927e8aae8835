#include "dualcap/direct/setup.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dualcap::direct {

Setup Setup::paper(double tracking_angle_deg, double speed_ratio, double approach_speed) {
  Setup s = of_defaults();
  s.control.tracking.tracking_angle = tracking_angle_deg * std::numbers::pi / 180.0;
  s.control.tracking.speed_ratio = speed_ratio;
  s.control.approach_speed = approach_speed;
  s.initial.approach_speed = approach_speed;
  s.propagate_geometry();
  return s;
}

void Setup::propagate_geometry() {
  contact.tip_radius = plant.tip_radius;
  contact.target_radius = plant.target.radius;
  base = {plant.base.width, plant.base.depth};
  control.tracking.target_radius = plant.target.radius;
}

void Setup::validate() const {
  plant.validate();
  integrator.validate();
  contact.validate();
  control.validate();
  if (!(std::isfinite(communication_step) && communication_step > 0.0)) {
    throw std::invalid_argument("communication_step must be finite and > 0 (got " +
                                std::to_string(communication_step) + ")");
  }
  if (contact_step != 0.0) {
    const double ratio = communication_step / contact_step;
    if (!(std::isfinite(contact_step) && contact_step > 0.0 && contact_step <= communication_step &&
          std::abs(ratio - std::round(ratio)) < 1e-9 * ratio)) {
      throw std::invalid_argument("contact_step must be 0 or divide communication_step (got " +
                                  std::to_string(contact_step) + ")");
    }
  }
  initial.validate();
  if (contact.tip_radius != plant.tip_radius || contact.target_radius != plant.target.radius ||
      base.width != plant.base.width || base.depth != plant.base.depth ||
      control.tracking.target_radius != plant.target.radius) {
    throw std::invalid_argument(
        "contact/controller geometry differs from the plant's: call propagate_geometry()");
  }
}

}  // namespace dualcap::direct
