#include "dualcap/sweep/direct_engine.hpp"

#include "dualcap/scenario/direct_run.hpp"

namespace dualcap::sweep {

scenario::RunSummary DirectEngine::run(const RunSpec& spec, RunObserver* observer) {
  spec.validate();
  return scenario::run_direct(spec.scenario, spec.options, trajectory_points(spec.scenario.plant, observer));
}

}  // namespace dualcap::sweep
