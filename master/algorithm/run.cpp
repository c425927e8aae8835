#include <cmath>
#include <stdexcept>
#include <string>

#include "dualcap/master/algorithm/communication_grid.hpp"
#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master {
namespace {

std::int64_t steps_per_output(const RunSettings& settings) {
  if (!settings.output_interval) return 1;
  const double interval = *settings.output_interval;
  const double ratio = interval / settings.step;
  const double nearest = std::round(ratio);
  if (!std::isfinite(interval) || interval <= 0.0 || nearest < 1.0 ||
      std::abs(ratio - nearest) > CommunicationGrid::kGridTolerance) {
    throw std::invalid_argument("output interval must be a positive integer multiple of the communication step " +
                                model::to_text(settings.step) + " (got " + model::to_text(interval) + ")");
  }
  return static_cast<std::int64_t>(nearest);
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
      for (auto* observer : observers) observer->on_step(time, sample);
      last_output = time;
      ++summary.output_points;
    };
    record(grid.start());
    for (std::int64_t n = 1; n <= grid.steps(); ++n) {
      const double from = grid.time(n - 1);
      const double to = grid.time(n);
      simulation.step(from, to - from);
      summary.steps = n;
      if (n % every == 0 || n == grid.steps()) record(to);
    }
    simulation.terminate();
  } catch (...) {
    notify_end(observers, last_output);
    throw;
  }
  for (auto* observer : observers) observer->on_end(grid.stop(), RunEnd::Completed);
  summary.end_time = grid.stop();
  return summary;
}

}  // namespace dualcap::master
