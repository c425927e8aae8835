// The communication step of the capture model's runs (case, sweep, reproduce, demo, bench)
// checked against the run before anything starts: refused when it does not fit the end time or
// gives more steps than master::kStepCountLimit (unless --force), warned about when it lies far
// outside the range the accuracy table covers.
#pragma once

#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>

#include "arguments.hpp"
#include "dualcap/controller/capture_controller.hpp"
#include "dualcap/master/algorithm/step_checks.hpp"
#include "dualcap/master/model/value_text.hpp"
#include "dualcap/sweep/design.hpp"
#include "dualcap/sweep/run_spec.hpp"

namespace dualcap::cli {

inline constexpr Flag kForceFlag{"--force", "", Arity::Switch,
                                 "run even when a step gives more than 1e7 communication steps"};

struct StepNames {
  const char* step = "run.step";
  const char* end = "run.end_time";
};

// Throws UsageError; adds a warning (once per distinct text) to `warnings`.
inline void check_step(double step, double end_time, bool force, std::set<std::string>& warnings, StepNames names = {}) {
  try {
    master::check_step_fits_run(end_time, step, force, {names.step, names.end, "--force"});
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (const auto warning = master::step_accuracy_warning(step, names.step)) warnings.insert(*warning);
}

// Beyond the accuracy table's range check: the controller's joint-rate servo, sampled at the
// step, is stable only below controller::servo_step_limit (1.4 ms at the default gain; Case 3
// at 2 ms ends in escape instead of capture).
inline void check_step(const sweep::RunSpec& spec, bool force, std::set<std::string>& warnings) {
  const double step = spec.communication_step;
  check_step(step, spec.options.rules.end_time, force, warnings);
  const double gain = spec.value("controller.control.joint_rate_gain");
  if (gain > 0.0 && step >= controller::servo_step_limit(gain)) {
    warnings.insert(StepNames{}.step + std::string(" ") + master::model::to_text(step) +
                    " s is at or above the joint-rate servo's stability limit " +
                    master::model::to_text(controller::servo_step_limit(gain)) +
                    " s (2 lambda_min / G with the paper robot's smallest joint inertia, G = controller.control.joint_rate_gain; "
                    "docs/MODEL.md §4): the arms may oscillate and the outcome is not the model's");
  }
}

// Every point of a design (a grid or Monte Carlo draws may vary step and end_time).
// A design that varies neither is checked on its base alone (a design may have 10^8 points).
inline void check_steps(const sweep::RunSpec& base, const sweep::Design& design, bool force, std::set<std::string>& warnings) {
  const StepNames names;
  bool varies_step = false;
  for (const sweep::Parameter* p : design.parameters()) varies_step = varies_step || p->name == names.step || p->name == names.end;
  if (!varies_step) {
    check_step(base, force, warnings);
    return;
  }
  for (std::size_t id = 0; id < design.size(); ++id) {
    const sweep::RunSpec spec = sweep::run_spec(base, design, id);
    try {
      check_step(spec, force, warnings);
    } catch (const UsageError& e) {
      throw UsageError("run " + std::to_string(id) + ": " + e.what());
    }
  }
}

inline void print_warnings(const char* command, const std::set<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "dualcap %s: warning: %s\n", command, w.c_str());
}

}  // namespace dualcap::cli
