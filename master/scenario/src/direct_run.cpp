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
  r.outcome.base_position = s.state.q.segment<2>(ix::base_x);
  r.outcome.target_position = s.state.q.segment<2>(ix::target_x);
  for (int k = 0; k < plant::kArms; ++k) {
    r.outcome.in_contact[k] = s.contacts[k].in_contact;
    r.outcome.elbow_angle[k] = s.state.q[ix::arm(k) + 1];
    r.normal_force[k] = s.contacts[k].normal_force;
  }
  r.impacts = s.control.sequence.impacts;
  r.target_spin = s.state.qdot[ix::target_theta];
  r.base_spin = s.state.qdot[ix::base_theta];
  return r;
}

RunSummary run_direct(const direct::Scenario& scenario, const RunOptions& options,
                      const StepObserver& observer) {
  direct::DirectSimulation sim(scenario, options.coupling);
  RunSummarizer summarizer(options.rules);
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
