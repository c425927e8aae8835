// The in-process engine: scenario::run_direct on the physics libraries (the master's loop over
// direct::InProcessSimulation), its trajectory rows made as the FMU engine's (trajectory_points).
#pragma once

#include "dualcap/sweep/run_engine.hpp"

namespace dualcap::sweep {

class DirectEngine final : public RunEngine {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "direct"; }
  scenario::RunSummary run(const RunSpec& spec, RunObserver* observer = nullptr) override;
};

}  // namespace dualcap::sweep
