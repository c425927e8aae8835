// A run's signals, step by step, as the outcome rules and the summary read them, and the
// summarizer that turns them into a RunSummary: the same code whichever path ran it.
#pragma once

#include <array>

#include "dualcap/plant/state.hpp"
#include "dualcap/scenario/outcome_monitor.hpp"
#include "dualcap/scenario/run_summary.hpp"

namespace dualcap::scenario {

struct RunSignals {
  OutcomeSignals outcome;
  std::array<double, 2> normal_force{0.0, 0.0};  // N
  std::array<int, 2> impacts{0, 0};              // as counted by the capture sequence
  double target_spin = 0.0;                      // rad/s
  double base_spin = 0.0;                        // rad/s
};

// The plant's part of the signals (base, target, elbows, spins), filled the same way by every
// engine from the plant state at the communication point.
void fill_plant_signals(const plant::PlantState& state, RunSignals& signals);

class RunSummarizer {
 public:
  RunSummarizer(const OutcomeRules& rules, const OutcomeModel& model) : monitor_(rules, model) {}
  // Returns true once the outcome is decided. The signals are finite: they are channels of the
  // run's samples, each checked by master::run before an observer sees it (a run with inf or NaN
  // ends there, naming the channel and the time), so they are not checked again here.
  bool update(const RunSignals& s);
  // Closes the run at its last point (undecided -> escape by time-out) and returns the summary.
  const RunSummary& finish();
  const RunSummary& summary() const { return summary_; }

 private:
  OutcomeMonitor monitor_;
  RunSummary summary_;
  bool started_ = false;
};

}  // namespace dualcap::scenario
