// The capture system from build/capture.ssp: its stepping order, the command of the issue's
// "done when", and its trajectory against the in-process engine (master/capture/direct) in the same loop, which
// couples the same libraries with the same sample-and-hold and the same order. Skipped until
// the three FMUs and the archive are built (target capture_ssp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "dualcap/direct/in_process_simulation.hpp"
#include "dualcap/master/model/value_text.hpp"
#include "dualcap/master/observer/recorder.hpp"
#include "dualcap/master/ssp/system_package.hpp"
#include "dualcap/master/system/system_simulation.hpp"
#include "support/run_process.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::master::testing {
namespace {

// Largest |co-simulation - in-process engine| over every state channel (m, rad, m/s, rad/s) in
// the first 0.5 s of Case 3: 0, bit for bit, since both engines call the same libraries with the
// same inputs in the same order and reach the same step ends through the same loop. A wrong order
// or hold shows at 1e-3 and more (Jacobi, one step of delay: 0.85 rad/s).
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

// The plant's positions and rates: the first 24 capture channels.
constexpr std::size_t kStateChannels = 2 * plant::kPlantDof;

struct Deviation {
  double largest = 0.0;  // max over time and channels of |cosim - direct|
  std::string where;
};

// Both engines through the master's one loop, each with a Recorder of the state channels.
Deviation deviation_from_direct(const System& system, CouplingAlgorithm algorithm, double stop) {
  const RunSettings settings{0.0, stop, 1e-3, std::nullopt};
  SystemSetup setup;
  setup.algorithm = algorithm;
  for (std::size_t i = 0; i < kStateChannels; ++i) setup.recorded.emplace_back(direct::capture_channel(i).name);
  SystemSimulation simulation(system, setup);
  Recorder cosimulation;
  Observer* observers[] = {&cosimulation};
  (void)run(simulation, settings, observers);

  direct::InProcessSimulation in_process(direct::Setup::paper(65.0, 7.0, 0.25));
  Recorder direct;
  observers[0] = &direct;
  (void)run(in_process, settings, observers);

  EXPECT_EQ(direct.times(), cosimulation.times());
  Deviation d;
  for (std::size_t i = 0; i < kStateChannels; ++i) {
    const std::string_view name = direct::capture_channel(i).name;
    const auto& expected = direct.numbers(name);
    const auto& got = cosimulation.numbers(name);
    for (std::size_t n = 0; n < std::min(expected.size(), got.size()); ++n) {
      const double difference = std::abs(got[n] - expected[n]);
      if (difference > d.largest) {
        d.largest = difference;
        d.where = std::string(name) + " at t = " + std::to_string(cosimulation.times()[n]);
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
  EXPECT_EQ(gauss_seidel.largest, 0.0) << gauss_seidel.where;
  // Jacobi delays the wrenches and torques by one more step: far from the library loop.
  const Deviation jacobi = deviation_from_direct(system(), CouplingAlgorithm::Jacobi, 0.5);
  RecordProperty("max_deviation_jacobi", model::to_text(jacobi.largest) + " (" + jacobi.where + ")");
  EXPECT_GT(jacobi.largest, 100.0 * std::max(gauss_seidel.largest, 1e-12)) << jacobi.where;
}

}  // namespace
}  // namespace dualcap::master::testing
