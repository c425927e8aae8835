#include "dualcap/scenario/direct_run.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dualcap::scenario {

RunSignals run_signals(const direct::StepSignals& s) {
  namespace ix = plant::index;
  RunSignals r;
  r.outcome.time = s.time;
  r.outcome.base_distance = s.base_distance;
  fill_plant_signals(s.state, r);
  for (int k = 0; k < plant::kArms; ++k) {
    r.outcome.in_contact[k] = s.contacts[k].in_contact;
    r.normal_force[k] = s.contacts[k].normal_force;
  }
  r.impacts = s.control.sequence.impacts;
  r.outcome.tracking_arm = s.control.sequence.tracking_arm;
  r.outcome.confluence_point = s.control.confluence_point;
  return r;
}

RunSummary run_direct(const direct::Scenario& scenario, const RunOptions& options,
                      const StepObserver& observer) {
  direct::DirectSimulation sim(scenario, options.coupling);
  RunSummarizer summarizer(options.rules, OutcomeModel::of(scenario.plant, scenario.control.grasp));
  // Half a tick of slack: the last point is the one that lands on the end time.
  const double tick = scenario.contact_step > 0.0 ? scenario.contact_step : scenario.communication_step;
  const double last_time = options.rules.end_time - 0.5 * tick;
  for (;;) {
    if (observer) observer(sim.signals());
    const bool decided = summarizer.update(run_signals(sim.signals()));
    if ((decided && options.stop_when_decided) || sim.time() >= last_time) break;
    const plant::AdvanceResult r = sim.step();
    if (!r.ok) {
      throw std::runtime_error("plant integration failed at t = " + std::to_string(sim.time()) +
                               " s: " + r.message);
    }
  }
  return summarizer.finish();
}

}  // namespace dualcap::scenario
