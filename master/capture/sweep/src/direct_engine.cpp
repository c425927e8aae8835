#include "dualcap/sweep/direct_engine.hpp"

#include "dualcap/direct/setup.hpp"
#include "dualcap/scenario/direct_run.hpp"

namespace dualcap::sweep {

scenario::RunSummary DirectEngine::run(const RunSpec& spec, RunObserver* observer) {
  // The libraries' structs set from the names, through the tables the FMUs declare from, and
  // checked (RunSpec::validate() without building them twice).
  const direct::Setup scenario = direct::Setup::validated(spec.settings, spec.communication_step, spec.contact_step);
  spec.options.rules.validate();
  return scenario::run_direct(scenario, spec.options, scenario::trajectory_points(scenario.plant, observer));
}

}  // namespace dualcap::sweep
