// The capture system from build/capture.ssp: its stepping order, the command of the issue's
// "done when", and its trajectory against the in-process library loop (master/direct), which
// couples the same libraries with the same sample-and-hold and the same order. Skipped until
// the three FMUs and the archive are built (target capture_ssp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "dualcap/direct/direct_simulation.hpp"
#include "dualcap/master/model/value_text.hpp"
#include "dualcap/master/observer/recorder.hpp"
#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system_simulation.hpp"
#include "support/run_process.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::master::testing {
namespace {

// Largest |co-simulation - library loop| over every state channel (m, rad, m/s, rad/s) in the
// first 0.5 s of Case 3. Measured: 0 (bit-identical; also over 10 s), since both paths call the
// same libraries with the same inputs in the same order. The bound leaves room for a last-bit
// difference between the FMU's step end t_n + h and the loop's t0 + (n+1) h, amplified over 500
// steps; a wrong order or hold shows at 1e-3 and more (Jacobi, one step of delay: 0.85 rad/s).
constexpr double kCaptureTolerance = 1e-12;

bool capture_built() { return std::filesystem::is_regular_file(CAPTURE_SSP); }

#define REQUIRE_CAPTURE_SSP()                                                                     \
  if (!capture_built()) GTEST_SKIP() << CAPTURE_SSP << " is not built yet (target capture_ssp)"

class CaptureSystem : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!capture_built()) return;
    system_ = new System(System::load(ssp::SystemPackage::open(CAPTURE_SSP).structure()));
  }
  static void TearDownTestSuite() {
    delete system_;
    system_ = nullptr;
  }
  static const System& system() { return *system_; }

 private:
  static inline System* system_ = nullptr;
};

TEST_F(CaptureSystem, StepsContactAndControllerBeforeThePlant) {
  REQUIRE_CAPTURE_SSP();
  std::vector<std::string> order;
  for (const std::size_t u : system().order().gauss_seidel) order.push_back(system().components()[u].name);
  EXPECT_EQ(order, (std::vector<std::string>{"contact", "controller", "plant"}));
  EXPECT_TRUE(system().order().lagging.empty());
  EXPECT_FALSE(system().components()[0].direct_feedthrough) << "the plant's outputs depend on its states only";
  EXPECT_TRUE(system().components()[1].direct_feedthrough);
  EXPECT_TRUE(system().components()[2].direct_feedthrough);
  EXPECT_EQ(system().couplings().size(), 62u);
  EXPECT_EQ(system().hints().step_size, 1e-3);
}

TEST_F(CaptureSystem, SimulateTenSecondsFromTheArchive) {
  REQUIRE_CAPTURE_SSP();
  const ScratchDir tmp("capture-tmp"), capture("capture-out"), results("capture-csv");
  const auto out = results.path() / "out.csv";
  const auto r = run_dualcap({"simulate", CAPTURE_SSP, "--stop", "10", "--output", out.string()}, tmp.path(), capture.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(tmp.empty()) << tmp.listing();
  const std::string csv = read_text(out);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 10001) << "header and t = 0, 0.001, ..., 10";
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const char* name : {"\"time\",\"plant.base.x\"", "\"contact.contact1\"", "\"controller.arm1.tau[1]\""}) {
    EXPECT_NE(header.find(name), std::string::npos) << name;
  }
  EXPECT_NE(csv.rfind("\n10,"), std::string::npos) << "the last row is the stop time exactly";
}

// Channel name -> index into PlantState q (or qdot for the rates).
struct StateChannel {
  const char* name;
  int index;
  bool rate;
};
constexpr StateChannel kStateChannels[] = {
    {"plant.base.x", 0, false},      {"plant.base.y", 1, false},      {"plant.base.theta", 2, false},
    {"plant.arm1.q[1]", 3, false},   {"plant.arm1.q[2]", 4, false},   {"plant.arm1.q[3]", 5, false},
    {"plant.arm2.q[1]", 6, false},   {"plant.arm2.q[2]", 7, false},   {"plant.arm2.q[3]", 8, false},
    {"plant.target.x", 9, false},    {"plant.target.y", 10, false},   {"plant.target.theta", 11, false},
    {"plant.base.vx", 0, true},      {"plant.base.vy", 1, true},      {"plant.base.omega", 2, true},
    {"plant.arm1.qd[1]", 3, true},   {"plant.arm1.qd[2]", 4, true},   {"plant.arm1.qd[3]", 5, true},
    {"plant.arm2.qd[1]", 6, true},   {"plant.arm2.qd[2]", 7, true},   {"plant.arm2.qd[3]", 8, true},
    {"plant.target.vx", 9, true},    {"plant.target.vy", 10, true},   {"plant.target.omega", 11, true},
};

struct Deviation {
  double largest = 0.0;  // max over time and channels of |cosim - direct|
  std::string where;
};

Deviation deviation_from_direct(const System& system, CouplingAlgorithm algorithm, double stop) {
  SystemSetup setup;
  setup.algorithm = algorithm;
  for (const auto& c : kStateChannels) setup.recorded.emplace_back(c.name);
  SystemSimulation simulation(system, setup);
  Recorder recorder;
  Observer* observers[] = {&recorder};
  (void)run(simulation, RunSettings{0.0, stop, 1e-3, std::nullopt}, observers);

  direct::DirectSimulation direct(direct::Scenario::paper(65.0, 7.0, 0.25));
  Deviation d;
  for (std::size_t n = 0; n < recorder.times().size(); ++n) {
    if (n > 0 && !direct.step().ok) throw std::runtime_error("the direct path failed");
    const auto& state = direct.signals().state;
    EXPECT_NEAR(direct.time(), recorder.times()[n], 1e-12);
    for (const auto& c : kStateChannels) {
      const double expected = c.rate ? state.qdot[c.index] : state.q[c.index];
      const double difference = std::abs(recorder.numbers(c.name)[n] - expected);
      if (difference > d.largest) {
        d.largest = difference;
        d.where = std::string(c.name) + " at t = " + std::to_string(recorder.times()[n]);
      }
    }
  }
  return d;
}

TEST_F(CaptureSystem, SameTrajectoryAsTheInProcessLibraryLoop) {
  REQUIRE_CAPTURE_SSP();
  // 0.5 s of Case 3 covers the approach and the first impacts (contact at about 0.23 s).
  const Deviation gauss_seidel = deviation_from_direct(system(), CouplingAlgorithm::GaussSeidel, 0.5);
  RecordProperty("max_deviation_gauss_seidel", model::to_text(gauss_seidel.largest));
  EXPECT_LT(gauss_seidel.largest, kCaptureTolerance) << gauss_seidel.where;
  // Jacobi delays the wrenches and torques by one more step: far from the library loop.
  const Deviation jacobi = deviation_from_direct(system(), CouplingAlgorithm::Jacobi, 0.5);
  RecordProperty("max_deviation_jacobi", model::to_text(jacobi.largest) + " (" + jacobi.where + ")");
  EXPECT_GT(jacobi.largest, 100.0 * std::max(gauss_seidel.largest, 1e-12)) << jacobi.where;
}

}  // namespace
}  // namespace dualcap::master::testing
