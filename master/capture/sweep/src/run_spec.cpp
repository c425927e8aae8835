#include "dualcap/sweep/run_spec.hpp"

#include <stdexcept>
#include <string>

namespace dualcap::sweep {

RunSpec RunSpec::paper_case(const scenario::PaperCase& c) {
  RunSpec spec;
  spec.settings = direct::paper_settings(c.tracking_angle_deg, c.speed_ratio, c.approach_speed);
  return spec;
}

double RunSpec::value(std::string_view name) const {
  for (const direct::Setting& s : settings) {
    if (s.name == name) return s.value;
  }
  throw std::invalid_argument("the capture system has no parameter " + std::string(name));
}

void RunSpec::validate() const {
  direct::validate(settings, communication_step, contact_step);
  options.rules.validate();
}

}  // namespace dualcap::sweep
