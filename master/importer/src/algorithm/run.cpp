#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "dualcap/master/algorithm/communication_grid.hpp"
#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/master/algorithm/step_checks.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master {
namespace {

std::int64_t steps_per_output(const RunSettings& settings) {
  if (!settings.output_interval) return 1;
  check_output_interval(*settings.output_interval, settings.step, "output interval");
  return static_cast<std::int64_t>(std::round(*settings.output_interval / settings.step));
}

// Every number of the sample finite? One pass over the contiguous values, branch-free (x - x
// is 0 for a finite x, NaN for inf and NaN), instead of a walk over the channels' records: the
// check runs at every output point of every run. Zeros sum to zero in any order, so four
// independent sums (vector lanes) answer as one would.
bool all_finite(std::span<const double> numbers) noexcept {
  constexpr std::size_t kLanes = 4;
  std::array<double, kLanes> zero{};
  std::size_t i = 0;
  for (; i + kLanes <= numbers.size(); i += kLanes) {
    for (std::size_t j = 0; j < kLanes; ++j) zero[j] += numbers[i + j] - numbers[i + j];
  }
  for (; i < numbers.size(); ++i) zero[0] += numbers[i] - numbers[i];
  return (zero[0] + zero[1]) + (zero[2] + zero[3]) == 0.0;
}

// A row with inf or NaN is garbage, and so is every row after it: the run ends at the first
// one, naming the variable and the time; the rows before it are kept (on_end with Failed).
void require_finite(const Sample& sample, double time) {
  if (all_finite(sample.numbers)) [[likely]] return;
  for (std::size_t c = 0; c < sample.channels.size(); ++c) {
    if (sample.channels[c].is_string()) continue;
    const double value = sample.number(c);
    if (std::isfinite(value)) continue;
    throw std::runtime_error(model::in_quotes(sample.channels[c].name) + " is " + model::to_text(value) + " at t = " +
                             model::to_text(time) + ": the run is stopped there; " +
                             "check the parameters and start values for values out of their physical range");
  }
}

void notify_end(std::span<Observer* const> observers, double time) noexcept {
  for (auto* observer : observers) {
    try {
      observer->on_end(time, RunEnd::Failed);
    } catch (...) {  // the run's own error is the one to report
    }
  }
}

}  // namespace

RunSummary run(Simulation& simulation, const RunSettings& settings, std::span<Observer* const> observers) {
  const CommunicationGrid grid(settings.start, settings.stop, settings.step,
                               simulation.can_handle_variable_step());
  const std::int64_t every = steps_per_output(settings);

  simulation.initialize(grid.start(), grid.stop());
  const auto channels = simulation.channels();
  for (auto* observer : observers) observer->on_start(channels);

  RunSummary summary;
  double last_output = grid.start();
  try {
    auto record = [&](double time) {
      const Sample sample = simulation.sample();
      require_finite(sample, time);
      for (auto* observer : observers) observer->on_step(time, sample);
      last_output = time;
      ++summary.output_points;
    };
    const auto stop_requested = [&] {
      for (const auto* observer : observers) {
        if (observer->stop_requested()) return true;
      }
      return false;
    };
    record(grid.start());
    if (stop_requested()) summary.end = RunEnd::Stopped;
    for (std::int64_t n = 1; n <= grid.steps() && summary.end != RunEnd::Stopped; ++n) {
      const double from = grid.time(n - 1);
      const double to = grid.time(n);
      simulation.step(from, to - from);
      summary.steps = n;
      if (n % every != 0 && n != grid.steps()) continue;
      record(to);
      if (stop_requested() && n != grid.steps()) summary.end = RunEnd::Stopped;
    }
    simulation.terminate();
  } catch (...) {
    notify_end(observers, last_output);
    throw;
  }
  for (auto* observer : observers) observer->on_end(last_output, summary.end);
  summary.end_time = last_output;
  return summary;
}

}  // namespace dualcap::master
