// SystemSimulation against independent computations: two coupled Dahlquist units (exact
// integration of each unit over a step, so the only error is the coupling's) under
// Gauss-Seidel and Jacobi, against the analytic solution and against the recurrences each
// algorithm must produce; a feedthrough in the loop; --set over bindings; every FMI type
// through a chain; system connectors; the refined step while a signal is true.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "dualcap/master/input/setting_error.hpp"
#include "dualcap/master/observer/recorder.hpp"
#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system_simulation.hpp"
#include "allocation_probe.hpp"
#include "support/allocation_counter.hpp"
#include "support/expect_error.hpp"
#include "support/system_files.hpp"

namespace dualcap::master::testing {
namespace {

const std::string kAllTypesFeedthroughPorts =
    connectors({connector("real_in", "input"), connector("real_out", "output"), connector("int_in", "input", "Integer"),
                connector("int_out", "output", "Integer"), connector("bool_in", "input", "Boolean"),
                connector("bool_out", "output", "Boolean"), connector("string_in", "input", "String"),
                connector("string_out", "output", "String"), connector("enum_in", "input", "Enumeration"),
                connector("enum_out", "output", "Enumeration")});

// Two feedthroughs, a -> b on every type (real offsets 0.5 and 0.25), declared in the order given.
std::string all_types_chain(const char* declared_first, const char* declared_second) {
  std::vector<std::string> chain;
  for (const char* port : {"real", "int", "bool", "string", "enum"}) {
    chain.push_back(connection("a", std::string(port) + "_out", "b", std::string(port) + "_in"));
  }
  return inline_reals({{"a.real_offset", 0.5}, {"b.real_offset", 0.25}}) + "<ssd:Elements>\n" +
         component(declared_first, "feedthrough", kAllTypesFeedthroughPorts) +
         component(declared_second, "feedthrough", kAllTypesFeedthroughPorts) + "</ssd:Elements>\n" +
         connections(chain);
}

struct Trajectory {
  std::vector<double> time;
  std::map<std::string, std::vector<double>> values;
  std::map<std::string, std::vector<std::string>> texts;
  std::int64_t refined = 0, sub_steps = 0;
};

class SystemRun : public ::testing::Test {
 protected:
  SystemRun() : folder_({"feedthrough", "coupled_dahlquist"}, "system-run") {}

  void load(const std::string& system, const std::string& tail = {}) {
    system_.emplace(System::load(ssp::SystemPackage::open(folder_.write(ssd(system, tail))).structure()));
  }
  Trajectory run(SystemSetup setup, double stop, double step) {
    SystemSimulation simulation(*system_, std::move(setup));
    Recorder recorder;
    Observer* observers[] = {&recorder};
    (void)master::run(simulation, RunSettings{0.0, stop, step, std::nullopt}, observers);
    Trajectory out;
    out.time = recorder.times();
    for (const auto& channel : recorder.channels()) {
      if (channel.is_string()) {
        out.texts[channel.name] = recorder.strings(channel.name);
      } else {
        out.values[channel.name] = recorder.numbers(channel.name);
      }
    }
    out.refined = simulation.refined_steps();
    out.sub_steps = simulation.sub_steps();
    return out;
  }
  SystemStartValue set(const char* assignment) const { return parse_system_start_value(*system_, assignment); }

  SystemFolder folder_;
  std::optional<System> system_;
};

// x_A(0) = 1, x_B(0) = 0, x' = -k x + c u each, coupled both ways.
constexpr double kK = 1.0, kC = 0.8;

class CoupledDahlquist : public SystemRun {
 protected:
  void SetUp() override {
    // "fine": a Boolean input of the system itself, the signal of the refinement test.
    load(connectors({connector("fine", "input", "Boolean")}) +
         inline_reals({{"A.k", kK}, {"A.c", kC}, {"A.x0", 1.0}, {"B.k", kK}, {"B.c", kC}, {"B.x0", 0.0}}) +
         "<ssd:Elements>\n" + component("A", "coupled_dahlquist", ode_ports()) +
         component("B", "coupled_dahlquist", ode_ports()) + "</ssd:Elements>\n" +
         connections({connection("A", "x", "B", "u"), connection("B", "x", "A", "u")}));
  }
  // Analytic: the sum decays at k - c, the difference at k + c.
  static double exact_a(double t) { return 0.5 * (std::exp((kC - kK) * t) + std::exp(-(kK + kC) * t)); }
  static double exact_b(double t) { return 0.5 * (std::exp((kC - kK) * t) - std::exp(-(kK + kC) * t)); }
  double max_error(CouplingAlgorithm algorithm, double h) {
    SystemSetup setup;
    setup.algorithm = algorithm;
    setup.recorded = {"A.x", "B.x"};
    const Trajectory r = run(setup, 2.0, h);
    double error = 0.0;
    for (std::size_t n = 0; n < r.time.size(); ++n) {
      error = std::max({error, std::abs(r.values.at("A.x")[n] - exact_a(r.time[n])),
                        std::abs(r.values.at("B.x")[n] - exact_b(r.time[n]))});
    }
    return error;
  }
};

TEST_F(CoupledDahlquist, EachAlgorithmProducesItsRecurrenceExactly) {
  const double h = 0.05;
  const double a = std::exp(-kK * h), b = (1.0 - a) * kC / kK;  // one exact step with the input held
  for (const auto algorithm : {CouplingAlgorithm::GaussSeidel, CouplingAlgorithm::Jacobi}) {
    SystemSetup setup;
    setup.algorithm = algorithm;
    setup.recorded = {"A.x", "B.x"};
    const Trajectory r = run(setup, 1.0, h);
    ASSERT_EQ(r.time.size(), 21u);
    double xa = 1.0, xb = 0.0;
    for (std::size_t n = 0; n < r.time.size(); ++n) {
      EXPECT_NEAR(r.values.at("A.x")[n], xa, 1e-15) << to_string(algorithm) << " n=" << n;
      EXPECT_NEAR(r.values.at("B.x")[n], xb, 1e-15) << to_string(algorithm) << " n=" << n;
      const double next_a = a * xa + b * xb;  // A steps first (declared first, both state units)
      // Gauss-Seidel: B steps on A's new output; Jacobi: on A's output at t_n.
      xb = a * xb + b * (algorithm == CouplingAlgorithm::GaussSeidel ? next_a : xa);
      xa = next_a;
    }
  }
}

TEST_F(CoupledDahlquist, BothAlgorithmsConvergeAtFirstOrderToTheAnalyticSolution) {
  for (const auto algorithm : {CouplingAlgorithm::GaussSeidel, CouplingAlgorithm::Jacobi}) {
    const double coarse = max_error(algorithm, 0.02);
    const double fine = max_error(algorithm, 0.01);
    RecordProperty(std::string(to_string(algorithm)) + "_error_h20ms", std::to_string(coarse));
    // A zero-order hold of the coupling: error proportional to h, small against the coupling.
    EXPECT_NEAR(coarse / fine, 2.0, 0.15) << to_string(algorithm);
    EXPECT_LT(coarse, 0.01) << to_string(algorithm);
  }
}

TEST_F(CoupledDahlquist, RefinedStepWhileASignalIsTrueEqualsTheFinerStep) {
  // While "fine" is true, 0.1 is cut into four: the same as stepping at 0.025.
  SystemSetup fine;
  fine.recorded = {"A.x", "B.x"};
  fine.start_values = {set("fine=true")};
  const Trajectory reference = run(fine, 1.0, 0.025);
  fine.refinement = StepRefinement{{"fine"}, 0.025};
  const Trajectory refined = run(fine, 1.0, 0.1);
  ASSERT_EQ(refined.time.size(), 11u);
  EXPECT_EQ(refined.refined, 10);
  EXPECT_EQ(refined.sub_steps, 40);
  for (std::size_t n = 0; n < refined.time.size(); ++n) {
    for (const char* x : {"A.x", "B.x"}) {
      EXPECT_NEAR(refined.values.at(x)[n], reference.values.at(x)[4 * n], 1e-14) << x << " n=" << n;
    }
  }
  // With the signal false (its default) the step is not refined.
  SystemSetup coarse;
  coarse.recorded = {"A.x", "B.x"};
  const Trajectory plain = run(coarse, 1.0, 0.1);
  coarse.refinement = StepRefinement{{"fine"}, 0.025};
  const Trajectory unrefined = run(coarse, 1.0, 0.1);
  EXPECT_EQ(unrefined.refined, 0);
  EXPECT_EQ(unrefined.values.at("A.x"), plain.values.at("A.x"));
  EXPECT_GT(std::abs(refined.values.at("B.x").back() - plain.values.at("B.x").back()), 1e-4);

  // Refined sub-steps allocate nothing either.
  SystemSimulation simulation(*system_, fine);
  simulation.initialize(0.0, 1.0);
  std::size_t allocations = 0;
  {
    const CountAllocations counter;
    for (int n = 0; n < 10; ++n) simulation.step(0.1 * n, 0.1);
    allocations = counter.count();
  }
  EXPECT_EQ(simulation.sub_steps(), 40);
  EXPECT_EQ(allocations, 0u);
}

class FeedthroughLoop : public SystemRun {
 protected:
  // ode.x -> ft.real_in, ft.real_out = real_in + offset -> ode.u; ode declared first.
  void SetUp() override {
    load(inline_reals({{"ode.k", 2.0}, {"ode.c", 1.5}, {"ode.x0", 1.0}, {"ft.real_offset", 0.25}}) +
         "<ssd:Elements>\n" + component("ode", "coupled_dahlquist", ode_ports()) +
         component("ft", "feedthrough", kAllTypesFeedthroughPorts) + "</ssd:Elements>\n" +
         connections({connection("ode", "x", "ft", "real_in"), connection("ft", "real_out", "ode", "u")}));
  }
};

TEST_F(FeedthroughLoop, GaussSeidelSamplesTheStateAtTnJacobiOneStepLater) {
  const double h = 0.1, a = std::exp(-2.0 * h), b = (1.0 - a) * 1.5 / 2.0, offset = 0.25;
  for (const auto algorithm : {CouplingAlgorithm::GaussSeidel, CouplingAlgorithm::Jacobi}) {
    SystemSetup setup;
    setup.algorithm = algorithm;
    setup.recorded = {"ode.x", "ft.real_out"};
    const Trajectory r = run(setup, 1.0, h);
    // Initialization propagated ft's output from ode's start value (get-after-set there).
    double x = 1.0, y = 1.0 + offset;
    for (std::size_t n = 0; n < r.time.size(); ++n) {
      EXPECT_NEAR(r.values.at("ode.x")[n], x, 1e-15) << to_string(algorithm) << " n=" << n;
      EXPECT_NEAR(r.values.at("ft.real_out")[n], y, 1e-15) << to_string(algorithm) << " n=" << n;
      if (algorithm == CouplingAlgorithm::GaussSeidel) {
        y = x + offset;  // ft steps first on x(t_n) ...
        x = a * x + b * y;  // ... and ode steps with it
      } else {
        const double held = y;  // ode steps on ft's output of t_n, computed from x(t_{n-1})
        y = x + offset;
        x = a * x + b * held;
      }
    }
  }
}

TEST_F(FeedthroughLoop, JacobiAddsOneStepOfCouplingDelay) {
  // Analytic: x' = -k x + c (x + offset) = (c - k) x + c offset, x -> x* = c offset / (k - c).
  const double k = 2.0, c = 1.5, offset = 0.25, settled = c * offset / (k - c);
  auto exact = [&](double t) { return settled + (1.0 - settled) * std::exp((c - k) * t); };
  auto error = [&](CouplingAlgorithm algorithm, double h) {
    SystemSetup setup;
    setup.algorithm = algorithm;
    setup.recorded = {"ode.x"};
    const Trajectory r = run(setup, 4.0, h);
    double largest = 0.0;
    for (std::size_t n = 0; n < r.time.size(); ++n) {
      largest = std::max(largest, std::abs(r.values.at("ode.x")[n] - exact(r.time[n])));
    }
    return largest;
  };
  const double gs = error(CouplingAlgorithm::GaussSeidel, 0.01);
  const double jacobi = error(CouplingAlgorithm::Jacobi, 0.01);
  RecordProperty("gauss_seidel_error_h10ms", std::to_string(gs));
  RecordProperty("jacobi_error_h10ms", std::to_string(jacobi));
  // Gauss-Seidel holds x(t_n) over [t_n, t_n+1]: on average h/2 late. Jacobi holds the feedthrough's
  // output of t_n, computed from x(t_n-1): 3h/2 late. The errors follow the delays.
  EXPECT_NEAR(jacobi / gs, 3.0, 0.3) << "gs " << gs << " jacobi " << jacobi;
  EXPECT_NEAR(gs / error(CouplingAlgorithm::GaussSeidel, 0.005), 2.0, 0.15);
  EXPECT_NEAR(jacobi / error(CouplingAlgorithm::Jacobi, 0.005), 2.0, 0.15);
}

TEST_F(FeedthroughLoop, StepsAndSamplesWithoutAllocating) {
  {
    const CountAllocations counter;  // the counter itself sees an allocation
    dualcap::testing::allocate_once();
    ASSERT_EQ(counter.count(), 1u);
  }
  for (const auto algorithm : {CouplingAlgorithm::GaussSeidel, CouplingAlgorithm::Jacobi}) {
    SystemSetup setup;
    setup.algorithm = algorithm;
    SystemSimulation simulation(*system_, setup);
    simulation.initialize(0.0, 1.0);
    double sum = 0.0;
    std::size_t allocations = 0;
    {
      const CountAllocations counter;
      for (int n = 0; n < 100; ++n) {
        simulation.step(0.01 * n, 0.01);
        sum += simulation.sample().number(0);
      }
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0u) << to_string(algorithm);
    EXPECT_TRUE(std::isfinite(sum));
    simulation.terminate();
  }
}

TEST_F(FeedthroughLoop, SetOverridesTheBinding) {
  SystemSetup set_k;
  set_k.start_values = {set("ode.k=3"), set("ode.c=0")};
  set_k.recorded = {"ode.x"};
  const Trajectory decay = run(set_k, 1.0, 0.1);
  ASSERT_EQ(decay.time.size(), 11u);
  for (std::size_t n = 0; n < decay.time.size(); ++n) {
    EXPECT_NEAR(decay.values.at("ode.x")[n], std::exp(-3.0 * decay.time[n]), 1e-14) << "n=" << n;
  }
}

TEST_F(FeedthroughLoop, RefusesBadRecordingAndRefinementNames) {
  SystemSetup unknown;
  unknown.recorded = {"ode.nope"};
  EXPECT_TRUE(contains_all(error_message<SettingError>([&] { SystemSimulation s(*system_, unknown); }),
                           {"recorded variables: no variable \"ode.nope\""}));
  SystemSetup real;
  real.refinement = StepRefinement{{"ode.x"}, 0.01};
  EXPECT_TRUE(contains_all(error_message<SettingError>([&] { SystemSimulation s(*system_, real); }),
                           {"refinement signal ode.x: the signal is Real, not Boolean"}));
  SystemSetup zero;
  zero.refinement = StepRefinement{{"ft.bool_out"}, 0.0};
  EXPECT_TRUE(contains_all(error_message<SettingError>([&] { SystemSimulation s(*system_, zero); }),
                           {"refinement step: must be finite and > 0"}));
  SystemSetup fixed;
  fixed.refinement = StepRefinement{{"ft.bool_out"}, 0.01};
  EXPECT_TRUE(contains_all(error_message<SettingError>([&] { SystemSimulation s(*system_, fixed); }),
                           {"component \"ft\" cannot change its communication step"}));
}

TEST_F(SystemRun, EveryTypeTravelsThroughAChainAndTheDefaultRecordsEveryOutput) {
  load(all_types_chain("b", "a"));
  SystemSetup setup;
  setup.start_values = {set("a.real_in=1.5"), set("a.int_in=-7"), set("a.bool_in=true"), set("a.string_in=hello"),
                        set("a.enum_in=green")};
  const Trajectory r = run(setup, 0.3, 0.1);
  EXPECT_EQ(r.values.count("b.real_out") + r.values.count("a.int_out") + r.texts.count("b.string_out"), 3u)
      << "every output of every component";
  for (std::size_t n = 0; n < r.time.size(); ++n) {  // also at t0: propagated in initialization
    EXPECT_EQ(r.values.at("b.real_out")[n], 1.5 + 0.5 + 0.25) << n;
    EXPECT_EQ(r.values.at("b.int_out")[n], -7.0) << n;
    EXPECT_EQ(r.values.at("b.bool_out")[n], 1.0) << n;
    EXPECT_EQ(r.texts.at("b.string_out")[n], "hello") << n;
    EXPECT_EQ(r.values.at("b.enum_out")[n], 2.0) << n;
  }
  EXPECT_EQ(system_->components()[system_->order().gauss_seidel.front()].name, "a");
}

// Channels named in an order that follows the signal table in places (copied as one block) and
// runs against it in others: each channel still shows its own variable.
TEST_F(SystemRun, RecordedChannelsInAnyOrderShowTheirOwnVariables) {
  load(all_types_chain("a", "b"));
  SystemSetup setup;
  setup.start_values = {set("a.real_in=1.5"), set("a.int_in=-7"), set("a.string_in=hi"), set("a.enum_in=green")};
  setup.recorded = {"b.enum_out", "b.int_out", "a.int_out", "a.enum_out", "b.real_out",
                    "a.real_out", "a.bool_out", "b.string_out", "a.string_out"};
  const Trajectory r = run(setup, 0.2, 0.1);
  const std::map<std::string, double> expected{{"a.int_out", -7.0}, {"b.int_out", -7.0}, {"a.enum_out", 2.0},
                                               {"b.enum_out", 2.0},  {"a.real_out", 2.0}, {"b.real_out", 2.25},
                                               {"a.bool_out", 0.0}};
  ASSERT_EQ(r.values.size(), expected.size());
  for (const auto& [name, value] : expected) {
    for (const double v : r.values.at(name)) EXPECT_EQ(v, value) << name;
  }
  for (const char* name : {"a.string_out", "b.string_out"}) {
    for (const auto& text : r.texts.at(name)) EXPECT_EQ(text, "hi") << name;
  }
}

TEST_F(SystemRun, SystemConnectorsCarryValuesInAndOut) {
  load(connectors({connector("level", "input"), connector("y", "output")}) +
       "<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>\n"
       "<ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>\n"
       "<ssv:Parameter name=\"level\"><ssv:Real value=\"4\"/></ssv:Parameter>\n"
       "<ssv:Parameter name=\"a.real_offset\"><ssv:Real value=\"0.5\"/></ssv:Parameter>\n"
       "</ssv:Parameters></ssv:ParameterSet>\n</ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\n" +
       "<ssd:Elements>\n" + component("a", "feedthrough", kAllTypesFeedthroughPorts) + "</ssd:Elements>\n" +
       connections({connection("", "level", "a", "real_in"), connection("a", "real_out", "", "y")}));
  const Trajectory bound = run({}, 0.2, 0.1);
  ASSERT_EQ(bound.values.size(), 1u) << "the default records the system's outputs";
  for (const double y : bound.values.at("y")) EXPECT_EQ(y, 4.5);
  SystemSetup setup;
  setup.start_values = {set("level=-1")};
  const Trajectory overridden = run(setup, 0.2, 0.1);
  for (const double y : overridden.values.at("y")) EXPECT_EQ(y, -0.5);
}

}  // namespace
}  // namespace dualcap::master::testing
