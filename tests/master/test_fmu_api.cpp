// The C++ API driving the test FMUs alone, against analytic results: the Dahlquist equation
// against exp and its RK4 order, bounce times of the ball against ballistics, the feedthrough
// unit for every type, a discarded step, logging and error reports.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "dualcap/master/algorithm/simulation.hpp"
#include "dualcap/master/fmi/errors.hpp"
#include "dualcap/master/fmi/fmu.hpp"
#include "dualcap/master/fmi/instance.hpp"
#include "dualcap/master/input/setting_error.hpp"
#include "dualcap/master/observer/recorder.hpp"
#include "dualcap/master/simulation/single_fmu.hpp"
#include "support/expect_error.hpp"
#include "support/paths.hpp"
#include "support/scratch_dir.hpp"
#include "support/zip_builder.hpp"

namespace dualcap::master {
namespace {

using testing::contains_all;
using testing::error_message;
using testing::ScratchDir;

LoadOptions in(const ScratchDir& dir, Logger logger = Logger{}) {
  LoadOptions options;
  options.temp_parent = dir.path();
  options.logger = std::move(logger);
  return options;
}

Recorder run_alone(const std::shared_ptr<const Fmu>& fmu, SingleFmuSetup setup, RunSettings settings) {
  SingleFmuSimulation simulation(fmu, std::move(setup));
  Recorder recorder;
  Observer* observers[] = {&recorder};
  run(simulation, settings, observers);
  return recorder;
}

// ---- Dahlquist: x' = -k x

double dahlquist_error_at_end(const std::shared_ptr<const Fmu>& fmu, double step) {
  SingleFmuSetup setup;
  setup.start_values = {parse_start_value(fmu->model(), "k=2"), parse_start_value(fmu->model(), "x0=3")};
  const auto record = run_alone(fmu, std::move(setup), RunSettings{0.0, 2.0, step, std::nullopt});
  return std::abs(record.numbers("x").back() - 3.0 * std::exp(-4.0));
}

TEST(FmuApi, DahlquistFollowsTheExponentialWithStartValuesApplied) {
  ScratchDir temp("api");
  const auto fmu = Fmu::load(testing::test_fmu("dahlquist.fmu"), in(temp));
  SingleFmuSetup setup;
  setup.start_values = {parse_start_value(fmu->model(), "k=2"), parse_start_value(fmu->model(), "x0=3")};
  const auto record = run_alone(fmu, std::move(setup), RunSettings{0.0, 2.0, 0.01, std::nullopt});
  ASSERT_EQ(record.times().size(), 201u);
  EXPECT_EQ(record.times().front(), 0.0);
  EXPECT_EQ(record.times().back(), 2.0);
  const auto& x = record.numbers("x");
  EXPECT_EQ(x.front(), 3.0);
  for (std::size_t n = 0; n < x.size(); ++n) {
    const double t = record.times()[n];
    EXPECT_NEAR(t, static_cast<double>(n) / 100.0, 4e-16) << n;  // t0 + n h, no drift
    EXPECT_NEAR(x[n], 3.0 * std::exp(-2.0 * t), 1e-8 * 3.0) << "t = " << t;
  }
}

TEST(FmuApi, DahlquistErrorFallsWithTheFourthPowerOfTheStep) {
  ScratchDir temp("api");
  const auto fmu = Fmu::load(testing::test_fmu("dahlquist.fmu"), in(temp));
  const double coarse = dahlquist_error_at_end(fmu, 0.08);
  const double medium = dahlquist_error_at_end(fmu, 0.04);
  const double fine = dahlquist_error_at_end(fmu, 0.02);
  const double order_1 = std::log2(coarse / medium);
  const double order_2 = std::log2(medium / fine);
  EXPECT_NEAR(order_1, 4.0, 0.15);
  EXPECT_NEAR(order_2, 4.0, 0.15);
}

TEST(FmuApi, TheLastStepIsShortenedOntoTheStopTime) {
  ScratchDir temp("api");
  const auto fmu = Fmu::load(testing::test_fmu("dahlquist.fmu"), in(temp));
  const auto record = run_alone(fmu, {}, RunSettings{0.0, 1.005, 0.01, 0.1});
  // Output every 10 steps, plus the stop time.
  ASSERT_EQ(record.times().size(), 12u);
  EXPECT_EQ(record.times().back(), 1.005);
  // A full last step would land at 1.01 and miss exp(-1.005) by about 5e-3.
  EXPECT_NEAR(record.numbers("x").back(), std::exp(-1.005), 1e-9);
}

TEST(FmuApi, TwoInstancesOfOneFmuAreIndependent) {
  ScratchDir temp("api");
  const auto fmu = Fmu::load(testing::test_fmu("dahlquist.fmu"), in(temp));
  Instance slow(fmu, "slow");
  Instance fast(fmu, "fast");
  const Instance::ValueReference k[] = {2};
  const Instance::ValueReference x[] = {0};
  const double slow_k[] = {0.5};
  const double fast_k[] = {5.0};
  slow.set_real(k, slow_k);
  fast.set_real(k, fast_k);
  for (auto* instance : {&slow, &fast}) {
    instance->setup_experiment(0.0, 1.0, std::nullopt);
    instance->enter_initialization_mode();
    instance->exit_initialization_mode();
  }
  for (int n = 0; n < 100; ++n) {
    slow.do_step(n * 0.01, 0.01);
    fast.do_step(n * 0.01, 0.01);
  }
  double xs[1] = {};
  double xf[1] = {};
  slow.get_real(x, xs);
  fast.get_real(x, xf);
  EXPECT_NEAR(xs[0], std::exp(-0.5), 1e-9);
  EXPECT_NEAR(xf[0], std::exp(-5.0), 1e-7);
  slow.terminate();
  fast.terminate();
}

// ---- Bouncing ball: analytic ballistics between bounces, v+ = -e v- at h = 0

struct Ballistics {
  double h0, v0, g, e, v_min;
  std::vector<double> bounce_times;  // until the ball rests or t_end
  std::vector<double> rebound_speeds;

  Ballistics(double h0_, double v0_, double g_, double e_, double v_min_, double t_end)
      : h0(h0_), v0(v0_), g(g_), e(e_), v_min(v_min_) {
    const double impact = std::sqrt(v0 * v0 + 2.0 * g * h0);  // speed at the first impact
    double t = (v0 + impact) / g;
    double speed = e * impact;
    while (t <= t_end) {
      bounce_times.push_back(t);
      if (speed < v_min) break;
      rebound_speeds.push_back(speed);
      t += 2.0 * speed / g;
      speed *= e;
    }
  }
  [[nodiscard]] double height(double t) const {
    if (bounce_times.empty() || t < bounce_times[0]) return h0 + v0 * t - 0.5 * g * t * t;
    std::size_t k = 0;
    while (k + 1 < bounce_times.size() && bounce_times[k + 1] <= t) ++k;
    if (k >= rebound_speeds.size()) return 0.0;  // resting
    const double s = t - bounce_times[k];
    return rebound_speeds[k] * s - 0.5 * g * s * s;
  }
  [[nodiscard]] int bounces_until(double t) const {
    return static_cast<int>(std::count_if(bounce_times.begin(), bounce_times.end(), [&](double b) { return b <= t; }));
  }
};

void expect_ball_matches_ballistics(double step) {
  ScratchDir temp("api");
  const auto fmu = Fmu::load(testing::test_fmu("bouncing_ball.fmu"), in(temp));
  SingleFmuSetup setup;
  setup.start_values = {parse_start_value(fmu->model(), "h0=2"), parse_start_value(fmu->model(), "v0=1.5"),
                        parse_start_value(fmu->model(), "e=0.8")};
  const double stop = 4.0;
  const auto record = run_alone(fmu, std::move(setup), RunSettings{0.0, stop, step, std::nullopt});
  const Ballistics exact(2.0, 1.5, 9.81, 0.8, 0.1, stop);
  ASSERT_GE(exact.bounce_times.size(), 5u);
  const auto& h = record.numbers("h");
  const auto& bounces = record.numbers("bounces");
  const auto& last = record.numbers("last_bounce");
  for (std::size_t n = 0; n < record.times().size(); ++n) {
    const double t = record.times()[n];
    const int expected = exact.bounces_until(t);
    ASSERT_EQ(bounces[n], expected) << "t = " << t;
    if (expected > 0) {
      EXPECT_NEAR(last[n], exact.bounce_times[static_cast<std::size_t>(expected - 1)], 1e-9) << "t = " << t;
    }
    EXPECT_NEAR(h[n], exact.height(t), 1e-9) << "t = " << t;
  }
  EXPECT_EQ(bounces.back(), static_cast<double>(exact.bounce_times.size()));
}

TEST(FmuApi, BouncingBallHitsTheGroundWhenBallisticsSays) { expect_ball_matches_ballistics(0.01); }

TEST(FmuApi, BouncingBallHandlesSeveralEventsInsideOneCommunicationStep) {
  // 0.5 s steps hold up to three bounces each: the events are located inside fmi2DoStep.
  expect_ball_matches_ballistics(0.5);
}

// ---- Feedthrough: every type, resources, zero-order hold of inputs

TEST(FmuApi, FeedthroughPassesEveryTypeAndReadsItsResources) {
  // A temporary directory whose path needs percent-encoding in the resource URI.
  ScratchDir temp("with space %20 and 100%");
  const auto fmu = Fmu::load(testing::test_fmu("feedthrough.fmu"), in(temp));
  EXPECT_NE(fmu->resource_uri().find("with%20space%20%2520%20and%20100%25"), std::string::npos) << fmu->resource_uri();
  EXPECT_TRUE(fmu->resource_uri().starts_with("file:///"));
  Instance ft(fmu, "ft");
  ft.setup_experiment(0.0, std::nullopt, std::nullopt);
  ft.enter_initialization_mode();
  ft.exit_initialization_mode();
  const Instance::ValueReference real_in[] = {0, 2};  // real_in, real_offset
  const double reals[] = {1.25, 0.5};
  ft.set_real(real_in, reals);
  const Instance::ValueReference int_in[] = {0, 2};  // int_in, enum_in
  const int ints[] = {-7, 3};
  ft.set_integer(int_in, ints);
  const Instance::ValueReference bool_in[] = {0};
  const fmi2::fmi2Boolean bools[] = {fmi2::fmi2True};
  ft.set_boolean(bool_in, bools);
  const Instance::ValueReference string_in[] = {0};
  const fmi2::fmi2String strings[] = {"ünïcode, \"quotes\""};
  ft.set_string(string_in, strings);
  ft.do_step(0.0, 0.1);

  const Instance::ValueReference real_out[] = {1};
  double real_value[1] = {};
  ft.get_real(real_out, real_value);
  EXPECT_EQ(real_value[0], 1.75);
  const Instance::ValueReference int_out[] = {1, 3};
  int int_value[2] = {};
  ft.get_integer(int_out, int_value);
  EXPECT_EQ(int_value[0], -7);
  EXPECT_EQ(int_value[1], 3);
  const Instance::ValueReference bool_out[] = {1};
  fmi2::fmi2Boolean bool_value[1] = {};
  ft.get_boolean(bool_out, bool_value);
  EXPECT_EQ(bool_value[0], fmi2::fmi2True);
  const Instance::ValueReference string_out[] = {1, 2};  // string_out, resource_text
  fmi2::fmi2String string_value[2] = {};
  ft.get_string(string_out, string_value);
  EXPECT_STREQ(string_value[0], "ünïcode, \"quotes\"");
  EXPECT_STREQ(string_value[1], "hello from the resources folder");
  ft.terminate();
}

TEST(FmuApi, InputsAreSampledAtTheStartOfEachStepAndHeld) {
  ScratchDir temp("api");
  const auto fmu = Fmu::load(testing::test_fmu("feedthrough.fmu"), in(temp));
  SingleFmuSetup setup;
  setup.inputs = InputTable::parse("time,real_in,int_in,bool_in\n0,0,0,0\n1,1,4,1\n2,3,8,0\n", fmu->model(), "in.csv");
  setup.recorded = {"real_out", "int_out", "bool_out", "string_out"};
  setup.start_values = {parse_start_value(fmu->model(), "string_in=held")};
  const auto record = run_alone(fmu, std::move(setup), RunSettings{0.0, 2.0, 0.25, std::nullopt});
  ASSERT_EQ(record.times().size(), 9u);
  // Independent expectation: u(t) of the table, sampled at t_n, seen at t_{n+1}.
  auto u_real = [](double t) { return t <= 1.0 ? t : 1.0 + 2.0 * (t - 1.0); };
  auto u_int = [](double t) { return t < 1.0 ? 0.0 : (t < 2.0 ? 4.0 : 8.0); };
  auto u_bool = [](double t) { return (t >= 1.0 && t < 2.0) ? 1.0 : 0.0; };
  for (std::size_t n = 0; n < record.times().size(); ++n) {
    const double sampled = n == 0 ? 0.0 : record.times()[n - 1];
    EXPECT_NEAR(record.numbers("real_out")[n], u_real(sampled), 1e-15) << n;
    EXPECT_EQ(record.numbers("int_out")[n], u_int(sampled)) << n;
    EXPECT_EQ(record.numbers("bool_out")[n], u_bool(sampled)) << n;
    EXPECT_EQ(record.strings("string_out")[n], "held");
  }
}

TEST(FmuApi, AStartValueAndAnInputColumnForOneInputAreRefused) {
  ScratchDir temp("api");
  const auto fmu = Fmu::load(testing::test_fmu("feedthrough.fmu"), in(temp));
  SingleFmuSetup setup;
  setup.inputs = InputTable::parse("time,real_in\n0,0\n", fmu->model(), "in.csv");
  setup.start_values = {parse_start_value(fmu->model(), "real_in=2")};
  EXPECT_TRUE(contains_all(error_message<SettingError>([&] { SingleFmuSimulation(fmu, std::move(setup)); }),
                           {"start value real_in: the input is also a column of the input table"}));
}

// ---- Discard, errors, logging

TEST(FmuApi, ADiscardedStepIsReportedWithTheLastSuccessfulTime) {
  ScratchDir temp("api");
  const auto fmu = Fmu::load(testing::test_fmu("discard.fmu"), in(temp));
  SingleFmuSimulation simulation(fmu, {});
  Recorder recorder;
  Observer* observers[] = {&recorder};
  try {
    run(simulation, RunSettings{0.0, 1.0, 0.1, std::nullopt}, observers);
    FAIL() << "no discard";
  } catch (const FmiDiscard& discard) {
    EXPECT_EQ(discard.status(), fmi2::fmi2Discard);
    EXPECT_STREQ(discard.function(), "fmi2DoStep");
    EXPECT_DOUBLE_EQ(discard.last_successful_time(), 0.5);
    EXPECT_TRUE(contains_all(discard.what(), {"instance \"discard\": fmi2DoStep(t=0.5, h=0.", "returned fmi2Discard",
                                              "cannot step past t_discard = 0.5", "last successful time 0.5"}));
  }
  EXPECT_EQ(recorder.end(), RunEnd::Failed);
  ASSERT_EQ(recorder.times().size(), 6u);
  EXPECT_DOUBLE_EQ(recorder.numbers("time_reached").back(), 0.5);
}

TEST(FmuApi, AFailedCallNamesTheFunctionTheStatusAndTheFmuMessage) {
  ScratchDir temp("api");
  const auto fmu = Fmu::load(testing::test_fmu("feedthrough.fmu"), in(temp));
  Instance ft(fmu, "ft");
  const Instance::ValueReference enum_in[] = {2};
  const int bad[] = {7};
  const auto message = error_message<FmiCallError>([&] { ft.set_integer(enum_in, bad); });
  EXPECT_TRUE(contains_all(message, {"instance \"ft\": fmi2SetInteger returned fmi2Error: \"", "value reference 2 rejected"}));
  EXPECT_EQ(ft.last_log_message(), "fmi2SetInteger: value reference 2 rejected");

  Instance early(fmu, "early");
  const auto call_order = error_message<FmiCallError>([&] { early.do_step(0.0, 0.1); });
  EXPECT_TRUE(contains_all(call_order, {"instance \"early\": fmi2DoStep(t=0, h=0.1) returned fmi2Error: \"fmi2DoStep: illegal call sequence\""}));
}

TEST(FmuApi, FmuMessagesReachTheSinkWithTheInstanceNameAndOnlyWhenEnabled) {
  ScratchDir temp("api");
  std::vector<std::string> lines;
  auto sink = [&](const LogRecord& r) {
    lines.push_back(std::string(to_string(r.level)) + "|" + std::string(r.instance) + "|" + std::string(r.category) + "|" +
                    std::string(r.message));
  };
  {
    const auto quiet = Fmu::load(testing::test_fmu("dahlquist.fmu"), in(temp, Logger(LogLevel::Warning, sink)));
    Instance instance(quiet, "quiet");
  }
  EXPECT_TRUE(lines.empty());  // the FMU's info message is neither requested (loggingOn) nor shown
  {
    const auto chatty = Fmu::load(testing::test_fmu("dahlquist.fmu"), in(temp, Logger(LogLevel::Debug, sink)));
    Instance instance(chatty, "chatty");
  }
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(contains_all(lines[0], {"info|chatty|logEvents|instantiated with resources at ", "/resources"}));
  lines.clear();
  {
    const auto fmu = Fmu::load(testing::test_fmu("feedthrough.fmu"), in(temp, Logger(LogLevel::Warning, sink)));
    Instance ft(fmu, "ft");
    const Instance::ValueReference enum_in[] = {2};
    const int bad[] = {9};
    EXPECT_THROW(ft.set_integer(enum_in, bad), FmiCallError);
  }
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "error|ft|logStatusError|enum_in = 9 is not a Color (1..3)");  // formatted from "%d"
  EXPECT_TRUE(temp.empty()) << temp.listing();
}

TEST(FmuApi, AnFmuThatCanBeInstantiatedOnlyOnceIsInstantiatedOnlyOnce) {
  ScratchDir work("api");
  ScratchDir temp("api");
  std::string xml = testing::read_text(testing::test_fmu_source("dahlquist.xml"));
  xml.replace(xml.find("<CoSimulation "), 14, "<CoSimulation canBeInstantiatedOnlyOncePerProcess=\"true\" ");
  const auto file = work.path() / "once.fmu";
  testing::write_fmu(file, xml, DAHLQUIST_BINARY, "dahlquist");
  const auto fmu = Fmu::load(file, in(temp));
  {
    Instance first(fmu, "first");
    EXPECT_TRUE(contains_all(error_message<LoadError>([&] { Instance second(fmu, "second"); }),
                             {"cannot create instance \"second\": the FMU can be instantiated only once per process"}));
  }
  Instance again(fmu, "again");  // the first one is gone
}

}  // namespace
}  // namespace dualcap::master
