#include "dualcap/scenario/capture_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "dualcap/direct/capture_channels.hpp"

namespace dualcap::scenario {

namespace {
using direct::UnitSignal;
}  // namespace

CaptureMonitor::CaptureMonitor(const RunOptions& options, const OutcomeModel& model, double step,
                               PointObserver points)
    : summarizer_(options.rules, model),
      stop_when_decided_(options.stop_when_decided),
      last_time_(options.rules.end_time - 0.5 * step),  // half a step of slack: the point on the end time
      points_(std::move(points)) {}

void CaptureMonitor::on_start(std::span<const master::Channel> channels) {
  index_.clear();
  for (std::size_t i = 0; i < direct::kCaptureChannelCount; ++i) {
    const std::string_view name = direct::capture_channel(i).name;
    std::size_t c = 0;
    while (c < channels.size() && channels[c].name != name) ++c;
    if (c == channels.size()) throw std::runtime_error("the simulation offers no capture signal " + std::string(name));
    index_.push_back(c);
  }
}

void CaptureMonitor::read_plant(const master::Sample& sample) {
  for (int i = 0; i < plant::kPlantDof; ++i) {
    state_.q[i] = sample.number(index_[static_cast<std::size_t>(i)]);
    state_.qdot[i] = sample.number(index_[static_cast<std::size_t>(plant::kPlantDof + i)]);
  }
}

void CaptureMonitor::on_step(double time, const master::Sample& sample) {
  if (have_plant_) {
    const auto unit = [&](UnitSignal u) { return sample.number(index_[direct::unit_channel_index(u)]); };
    RunSignals& s = signals_;
    s.outcome.time = point_time_;
    s.outcome.in_contact = {unit(UnitSignal::contact1) != 0.0, unit(UnitSignal::contact2) != 0.0};
    s.outcome.base_distance = unit(UnitSignal::base_distance);
    fill_plant_signals(state_, s);
    s.normal_force = {unit(UnitSignal::normal_force1), unit(UnitSignal::normal_force2)};
    s.impacts = {static_cast<int>(unit(UnitSignal::impacts1)), static_cast<int>(unit(UnitSignal::impacts2))};
    s.outcome.tracking_arm = static_cast<int>(unit(UnitSignal::tracking_arm)) - 1;  // 0 none, 1, 2 -> -1, 0, 1
    s.outcome.confluence_point = {unit(UnitSignal::confluence_x), unit(UnitSignal::confluence_y)};
    if (points_) points_({s, state_, static_cast<controller::Phase>(static_cast<int>(unit(UnitSignal::phase)))});
    const bool decided = summarizer_.update(s);
    stop_ = (decided && stop_when_decided_) || point_time_ >= last_time_;
  }
  read_plant(sample);
  point_time_ = time;
  have_plant_ = true;
}

master::RunSettings capture_run_settings(double step, double end_time) {
  // The last point judged: the first on the grid within half a step of the end time.
  const double last = std::max(0.0, std::ceil(end_time / step - 0.5));
  return {0.0, (last + 1.0) * step, step, std::nullopt};
}

RunSummary run_capture(master::Simulation& simulation, const RunOptions& options, const OutcomeModel& model,
                       double step, const PointObserver& points) {
  CaptureMonitor monitor(options, model, step, points);
  master::Observer* observers[] = {&monitor};
  master::run(simulation, capture_run_settings(step, options.rules.end_time), observers);
  return monitor.finish();
}

}  // namespace dualcap::scenario
