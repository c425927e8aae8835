// A whole run on the in-process path (the physics libraries coupled directly).
#pragma once

#include <functional>

#include "dualcap/direct/direct_simulation.hpp"
#include "dualcap/scenario/run_summary.hpp"

namespace dualcap::scenario {

struct RunOptions {
  OutcomeRules rules;
  bool stop_when_decided = true;  // false: keep simulating to rules.end_time (for figures)
  direct::ContactCoupling coupling = direct::ContactCoupling::sampled;
};

// Observer of every communication point (t = t0 included); recording stays out of the loop.
using StepObserver = std::function<void(const direct::StepSignals&)>;

RunSignals run_signals(const direct::StepSignals& s);

// Throws std::runtime_error with the integrator's message if the plant fails.
RunSummary run_direct(const direct::Scenario& scenario, const RunOptions& options,
                      const StepObserver& observer = {});

}  // namespace dualcap::scenario
