// A whole run on the in-process engine: the physics libraries coupled directly
// (direct::InProcessSimulation), through the one capture run (capture_run.hpp).
#pragma once

#include "dualcap/direct/setup.hpp"
#include "dualcap/scenario/capture_run.hpp"

namespace dualcap::scenario {

// Throws std::runtime_error with the integrator's message if the plant fails.
RunSummary run_direct(const direct::Setup& scenario, const RunOptions& options, const PointObserver& points = {});

}  // namespace dualcap::scenario
