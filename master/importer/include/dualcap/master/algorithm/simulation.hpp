// What the master steps: one FMU instance (simulation/single_fmu.hpp) or a system of connected
// instances. The algorithm (run) owns the time grid and the observers; a Simulation only
// initialises, advances by one communication step, and exposes its recorded channels.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "dualcap/master/observer/observer.hpp"

namespace dualcap::master {

class Simulation {
 public:
  virtual ~Simulation() = default;

  // Fixed before initialize(): names, types and slots of the recorded signals.
  [[nodiscard]] virtual std::span<const Channel> channels() const = 0;
  // May the last communication step be shorter than the others?
  [[nodiscard]] virtual bool can_handle_variable_step() const = 0;
  // Everything up to and including exiting initialization mode.
  virtual void initialize(double start, double stop) = 0;
  // Advances from communication point `time` by `step_size`.
  virtual void step(double time, double step_size) = 0;
  // The recorded channels now; the view is valid until the next call on the simulation.
  [[nodiscard]] virtual Sample sample() = 0;
  virtual void terminate() = 0;
};

struct RunSettings {
  double start = 0.0;
  double stop = 1.0;
  double step = 1e-3;
  // An integer multiple of the step; default: every step. The stop time is always recorded.
  std::optional<double> output_interval;
};

struct RunSummary {
  std::int64_t steps = 0;
  std::int64_t output_points = 0;
  double end_time = 0.0;
  RunEnd end = RunEnd::Completed;  // Stopped: an observer ended the run before the stop time
};

// The one stepping loop of every run (a system, a single FMU, the in-process engine): the grid,
// the observers at each output point, the end when an observer asks for it.
// Throws std::invalid_argument for bad settings (before the simulation is touched) and lets
// the simulation's errors (FmiCallError, FmiDiscard, ...) propagate after telling the observers.
RunSummary run(Simulation& simulation, const RunSettings& settings, std::span<Observer* const> observers);

}  // namespace dualcap::master
