#include "dualcap/sweep/run_spec.hpp"

namespace dualcap::sweep {

RunSpec RunSpec::paper_case(const scenario::PaperCase& c) {
  RunSpec spec;
  spec.scenario = direct::Scenario::paper(c.tracking_angle_deg, c.speed_ratio, c.approach_speed);
  return spec;
}

void RunSpec::validate() const {
  scenario.validate();
  options.rules.validate();
}

}  // namespace dualcap::sweep
