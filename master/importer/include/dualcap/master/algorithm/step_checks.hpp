// Checks of a communication step against the run it is to drive, made before anything runs: a
// step longer than the run gives no communication point inside it (and a verdict read off the
// start state), and a step so fine that the run takes hours starts silently without them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace dualcap::master {

// More communication steps than this are refused unless forced: 1e7 steps of the capture system
// take about an hour on one core; a run that needs more is almost always a typo in the step.
inline constexpr std::int64_t kStepCountLimit = 10'000'000;

// The steps `dualcap accuracy` measures (README, "Accuracy of the coupling"): 0.25 .. 2 ms.
inline constexpr double kAccuracyTableFinestStep = 0.25e-3;
inline constexpr double kAccuracyTableCoarsestStep = 2e-3;

// How the caller names what it checks: the library does not know a front end's flags.
struct StepCheckNames {
  std::string_view step;      // how the user named the step ("--step", "run.step")
  std::string_view duration;  // ... and the run's length ("the run from start to stop", "run.end_time")
  std::string_view force;     // what lifts the step-count limit ("--force")
};

// std::invalid_argument when `step` > `duration` (> 0), or when duration / step exceeds
// kStepCountLimit and `force` is false. Non-positive or non-finite values are left to the
// CommunicationGrid's own checks.
void check_step_fits_run(double duration, double step, bool force, const StepCheckNames& names);

// A warning when `step` lies far outside the accuracy table's range (below a tenth of its finest
// or above twice its coarsest step), for the capture model's commands; nullopt otherwise.
[[nodiscard]] std::optional<std::string> step_accuracy_warning(double step, std::string_view step_name);

// std::invalid_argument unless `interval` is a positive integer multiple of `step` (the rule of
// simulate's --output-interval); `name` names the interval in the message, as the caller calls it.
void check_output_interval(double interval, double step, std::string_view name);

}  // namespace dualcap::master
