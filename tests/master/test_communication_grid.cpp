// Communication points t0 + n h without drift, the last step on the stop time, output points,
// what observers see when a run fails or when one of them ends it, and the sub-steps of a
// refined step.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "dualcap/master/algorithm/communication_grid.hpp"
#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/master/algorithm/sub_steps.hpp"
#include "dualcap/master/observer/recorder.hpp"
#include "support/expect_error.hpp"

namespace dualcap::master {
namespace {

using testing::contains_all;
using testing::error_message;

TEST(CommunicationGrid, PointsComeFromTheStepCounterNotFromASum) {
  const CommunicationGrid grid(0.0, 100.0, 1e-4, false);
  ASSERT_EQ(grid.steps(), 1'000'000);
  double accumulated = 0.0;
  double worst_grid = 0.0;
  double worst_sum = 0.0;
  for (std::int64_t n = 1; n <= grid.steps(); ++n) {
    accumulated += 1e-4;
    const double exact = static_cast<double>(n) / 1e4;  // correctly rounded n/10000
    worst_grid = std::max(worst_grid, std::abs(grid.time(n) - exact));
    worst_sum = std::max(worst_sum, std::abs(accumulated - exact));
  }
  EXPECT_LE(worst_grid, 3e-14);            // the representation error of h, times n, plus one rounding
  EXPECT_GT(worst_sum, 30 * worst_grid);  // what the grid avoids
  EXPECT_EQ(grid.time(grid.steps()), 100.0);
  EXPECT_FALSE(grid.shortened_last_step());
}

TEST(CommunicationGrid, RoundingOfTheRatioDoesNotAddAStep) {
  // (0.3 - 0) / 0.1 = 2.9999999999999996 in doubles: three steps, the last one on 0.3.
  const CommunicationGrid grid(0.0, 0.3, 0.1, false);
  EXPECT_EQ(grid.steps(), 3);
  EXPECT_EQ(grid.time(3), 0.3);
  EXPECT_FALSE(grid.shortened_last_step());
}

TEST(CommunicationGrid, TheLastStepIsShortenedOntoTheStopTime) {
  const CommunicationGrid grid(1.0, 2.05, 0.1, true);
  EXPECT_EQ(grid.steps(), 11);
  EXPECT_TRUE(grid.shortened_last_step());
  EXPECT_DOUBLE_EQ(grid.time(10), 2.0);
  EXPECT_EQ(grid.time(11), 2.05);
  EXPECT_NEAR(grid.time(11) - grid.time(10), 0.05, 1e-12);
}

TEST(CommunicationGrid, RefusesAShorterLastStepTheFmuCannotTake) {
  const auto message = error_message<std::invalid_argument>([] { CommunicationGrid(0.0, 1.05, 0.1, false); });
  EXPECT_TRUE(contains_all(message, {"stop time 1.05 is not start + n * step", "canHandleVariableCommunicationStepSize"}));
}

TEST(CommunicationGrid, RefusesInvalidSettingsNamingTheFieldAndValue) {
  EXPECT_TRUE(contains_all(error_message<std::invalid_argument>([] { CommunicationGrid(0, 1, 0, true); }),
                           {"communication step must be finite and > 0 (got 0)"}));
  EXPECT_TRUE(contains_all(error_message<std::invalid_argument>([] { CommunicationGrid(0, 1, -0.5, true); }),
                           {"communication step", "(got -0.5)"}));
  EXPECT_TRUE(contains_all(error_message<std::invalid_argument>([] { CommunicationGrid(2, 1, 0.1, true); }),
                           {"stop time must be not before the start time 2 (got 1)"}));
  EXPECT_TRUE(contains_all(error_message<std::invalid_argument>([] { CommunicationGrid(0, NAN, 0.1, true); }),
                           {"stop time must be finite"}));
  EXPECT_TRUE(contains_all(error_message<std::invalid_argument>([] { CommunicationGrid(0, 1e9, 1e-9, true); }),
                           {"at most 1e12 steps"}));
}

// A Simulation that records how it is driven and reports its own time as a channel.
class ProbeSimulation final : public Simulation {
 public:
  explicit ProbeSimulation(bool variable_step, double fail_at = INFINITY)
      : variable_step_(variable_step), fail_at_(fail_at) {}
  std::span<const Channel> channels() const override { return channels_; }
  bool can_handle_variable_step() const override { return variable_step_; }
  void initialize(double start, double) override { now_ = start; initialized = true; }
  void step(double time, double step_size) override {
    if (time != now_) throw std::logic_error("step does not continue from the last point");
    if (time >= fail_at_) throw std::runtime_error("probe failure");
    sizes.push_back(step_size);
    now_ = time + step_size;
  }
  Sample sample() override {
    value_[0] = now_;
    return Sample{channels_, value_, {}};
  }
  void terminate() override { terminated = true; }

  std::vector<double> sizes;
  bool initialized = false;
  bool terminated = false;

 private:
  bool variable_step_;
  double fail_at_;
  double now_ = 0.0;
  std::vector<Channel> channels_{Channel{"now", model::VariableType::Real, "s", 0}};
  std::array<double, 1> value_{};
};

TEST(Run, StepsOnTheGridAndRecordsEveryOutputIntervalAndTheStop) {
  ProbeSimulation probe(true);
  Recorder recorder;
  Observer* observers[] = {&recorder};
  const auto summary = run(probe, RunSettings{0.0, 1.05, 0.1, 0.3}, observers);
  EXPECT_EQ(summary.steps, 11);
  ASSERT_EQ(probe.sizes.size(), 11u);
  EXPECT_NEAR(probe.sizes.back(), 0.05, 1e-12);
  EXPECT_TRUE(probe.terminated);
  const std::vector<double> expected{0.0, 0.3, 0.6, 0.9, 1.05};
  ASSERT_EQ(recorder.times().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(recorder.times()[i], expected[i], 1e-12);
    EXPECT_NEAR(recorder.numbers("now")[i], expected[i], 1e-12);  // the sample is taken at that time
  }
  EXPECT_EQ(recorder.times().back(), 1.05);
  EXPECT_EQ(recorder.end(), RunEnd::Completed);
}

TEST(Run, RefusesAnOutputIntervalThatIsNotAMultipleOfTheStep) {
  ProbeSimulation probe(true);
  const auto message = error_message<std::invalid_argument>([&] { run(probe, RunSettings{0, 1, 0.1, 0.15}, {}); });
  EXPECT_TRUE(contains_all(message, {"output interval must be a positive integer multiple of the communication step 0.1 (got 0.15)"}));
  EXPECT_FALSE(probe.initialized);  // refused before the simulation is touched
}

TEST(Run, ObserversAreToldWhenARunFails) {
  ProbeSimulation probe(true, 0.45);
  Recorder recorder;
  Observer* observers[] = {&recorder};
  EXPECT_THROW(run(probe, RunSettings{0.0, 1.0, 0.1, std::nullopt}, observers), std::runtime_error);
  EXPECT_EQ(recorder.end(), RunEnd::Failed);
  ASSERT_EQ(recorder.times().size(), 6u);  // 0 .. 0.5; the step from 0.5 failed
  EXPECT_NEAR(recorder.times().back(), 0.5, 1e-12);
  EXPECT_FALSE(probe.terminated);
}

// Asks for the end once the probe's clock has reached `at`.
class StopAt final : public Observer {
 public:
  explicit StopAt(double at) : at_(at) {}
  void on_start(std::span<const Channel>) override {}
  void on_step(double, const Sample& sample) override { stop_ = sample.number(0) >= at_ - 1e-12; }
  void on_end(double time, RunEnd how) override {
    end_time = time;
    end = how;
  }
  bool stop_requested() const noexcept override { return stop_; }
  double end_time = -1.0;
  RunEnd end = RunEnd::Failed;

 private:
  double at_;
  bool stop_ = false;
};

TEST(Run, AnObserverEndsTheRunAtTheOutputPointItAsksAt) {
  ProbeSimulation probe(true);
  Recorder recorder;
  StopAt stop(0.3);
  Observer* observers[] = {&recorder, &stop};
  const auto summary = run(probe, RunSettings{0.0, 1.0, 0.1, std::nullopt}, observers);
  EXPECT_EQ(summary.steps, 3);
  EXPECT_EQ(summary.end, RunEnd::Stopped);
  EXPECT_NEAR(summary.end_time, 0.3, 1e-12);
  EXPECT_EQ(probe.sizes.size(), 3u);  // no step after the one it asked at
  EXPECT_TRUE(probe.terminated);
  EXPECT_EQ(recorder.end(), RunEnd::Stopped);  // every observer is told, with the last point
  EXPECT_NEAR(stop.end_time, 0.3, 1e-12);
  ASSERT_EQ(recorder.times().size(), 4u);
  EXPECT_NEAR(recorder.times().back(), 0.3, 1e-12);
}

TEST(Run, AStopAskedAtTheStartTakesNoStepAndOneAtTheStopTimeIsACompletedRun) {
  ProbeSimulation at_start(true);
  StopAt now(0.0);
  Observer* first[] = {&now};
  const auto a = run(at_start, RunSettings{0.0, 1.0, 0.1, std::nullopt}, first);
  EXPECT_EQ(a.steps, 0);
  EXPECT_EQ(a.end, RunEnd::Stopped);
  EXPECT_TRUE(at_start.sizes.empty());

  ProbeSimulation at_end(true);
  StopAt last(1.0);
  Observer* second[] = {&last};
  const auto b = run(at_end, RunSettings{0.0, 1.0, 0.1, std::nullopt}, second);
  EXPECT_EQ(b.steps, 10);
  EXPECT_EQ(b.end, RunEnd::Completed);
  EXPECT_EQ(last.end, RunEnd::Completed);
}

TEST(SubSteps, CutAStepIntoEqualPartsOfAtMostTheFineStepEndingOnItsEnd) {
  const SubSteps cut(0.3, 0.1, 0.03);
  EXPECT_EQ(cut.count(), 4);  // ceil(0.1 / 0.03)
  std::vector<std::pair<double, double>> steps;
  cut.for_each([&](double from, double size) { steps.emplace_back(from, size); });
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(steps.front().first, 0.3);
  for (std::size_t k = 1; k < steps.size(); ++k) EXPECT_EQ(steps[k].first, steps[k - 1].first + steps[k - 1].second);
  EXPECT_EQ(steps.back().first + steps.back().second, 0.3 + 0.1);  // the step's end, to the bit
  EXPECT_NEAR(steps[1].second, 0.025, 1e-15);
  EXPECT_EQ(SubSteps(0.0, 1e-3, 1e-4).count(), 10);  // a divisor within the grid's tolerance
  EXPECT_EQ(SubSteps(0.0, 1e-3, 1e-2).count(), 1);   // a step already finer is one sub-step
}

}  // namespace
}  // namespace dualcap::master
