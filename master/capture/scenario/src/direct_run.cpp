#include "dualcap/scenario/direct_run.hpp"

#include "dualcap/direct/in_process_simulation.hpp"

namespace dualcap::scenario {

RunSummary run_direct(const direct::Setup& scenario, const RunOptions& options, const PointObserver& points) {
  direct::InProcessSimulation simulation(scenario, options.coupling);
  return run_capture(simulation, options, OutcomeModel::of(scenario.plant, scenario.control.grasp),
                     scenario.communication_step, points);
}

}  // namespace dualcap::scenario
