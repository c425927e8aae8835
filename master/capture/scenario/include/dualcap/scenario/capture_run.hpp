// One capture run, on either engine: the master's stepping loop (master::run) over a Simulation
// that offers the capture channels (direct/capture_channels.hpp), the capture system of three
// FMUs or the in-process libraries, with a CaptureMonitor as its observer. The engines differ only
// in how a step is taken.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "dualcap/controller/capture_sequence.hpp"
#include "dualcap/direct/direct_simulation.hpp"
#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/scenario/run_options.hpp"
#include "dualcap/scenario/run_summarizer.hpp"
#include "dualcap/scenario/trajectory_point.hpp"

namespace dualcap::scenario {

// One communication point t_n as the outcome rules judge it: the plant at t_n with what the
// contact and the controller computed from it.
struct CapturePoint {
  const RunSignals& signals;
  const plant::PlantState& state;
  controller::Phase phase;
};
// Sees every point from t = 0 on, before the outcome rules; must not allocate.
using PointObserver = std::function<void(const CapturePoint&)>;

// The outcome monitor and the point observer as one master::Observer. An FMU reports what it
// computed at t_n after its step from t_n, so the sample at t_{n+1} completes the point t_n: the
// plant's channels of the previous sample, the contact's and the controller's of this one.
class CaptureMonitor final : public master::Observer {
 public:
  // `step`: the communication step; the last point judged is the one that lands on the end time.
  CaptureMonitor(const RunOptions& options, const OutcomeModel& model, double step, PointObserver points);

  // Throws std::runtime_error naming a capture channel the simulation does not offer.
  void on_start(std::span<const master::Channel> channels) override;
  void on_step(double time, const master::Sample& sample) override;
  void on_end(double /*time*/, master::RunEnd /*how*/) override {}
  [[nodiscard]] bool stop_requested() const noexcept override { return stop_; }

  // Closes the run at its last point (undecided: escape by the end time).
  [[nodiscard]] const RunSummary& finish() { return summarizer_.finish(); }

 private:
  void read_plant(const master::Sample& sample);

  RunSummarizer summarizer_;
  bool stop_when_decided_;
  double last_time_;
  PointObserver points_;
  std::vector<std::size_t> index_;  // channel of each capture channel, in capture_channel order
  plant::PlantState state_;         // the plant at point_time_
  double point_time_ = 0.0;
  bool have_plant_ = false;
  bool stop_ = false;
  RunSignals signals_;
};

// The grid of a capture run of `step` up to `end_time`: its last point is judged once the step
// after it is taken, so the loop runs one step beyond (to the grid point nearest the end time).
[[nodiscard]] master::RunSettings capture_run_settings(double step, double end_time);

// The point observer that shows each point to `observer` as a TrajectoryRow, the robot drawn by
// its own kinematics; empty without an observer. Both engines use it.
[[nodiscard]] PointObserver trajectory_points(const plant::PlantParameters& plant, RunObserver* observer);

// Runs `simulation` (fresh, not initialised) with the outcome rules and returns the summary. The
// simulation's errors propagate (the monitor has seen the points before them).
RunSummary run_capture(master::Simulation& simulation, const RunOptions& options, const OutcomeModel& model,
                       double step, const PointObserver& points = {});

}  // namespace dualcap::scenario
