// Options checked before any work: counts bounded with the limit named (no hang on a huge
// --per-cell or --monte-carlo), a variable set twice through an alias and its name refused in a
// grid, a distribution file and a set of --set values, and --strict on case and sweep.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "edge_support.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::edges {
namespace {

using master::testing::read_text;
using master::testing::ScratchDir;
using master::testing::write_text;

class OptionChecks : public ::testing::Test {
 protected:
  Result dualcap(const std::vector<std::string>& arguments) {
    return run_dualcap(arguments, work_.path(), tmp_.path(), capture_.path());
  }
  // Refused with `exit_code` and `message`, without a folder or file made.
  void expect_refused(const std::vector<std::string>& arguments, const std::string& message, int exit_code = 2) {
    SCOPED_TRACE(arguments.front() + " " + arguments.back());
    const auto start = std::chrono::steady_clock::now();
    const Result r = dualcap(arguments);
    EXPECT_EQ(r.exit_code, exit_code) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << "expected: " << message << "\ngot: " << r.err;
    EXPECT_FALSE(std::filesystem::exists(work_.path() / "out")) << "a refused run made its output folder";
    // Refused at once, not after drawing or checking every run (a wide bound: no timing claim).
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  }
  std::string file(const char* name, const std::string& text) {
    write_text(work_.path() / name, text);
    return name;
  }

  ScratchDir work_{"options-work"};
  ScratchDir tmp_{"options-tmp"};
  ScratchDir capture_{"options-capture"};
};

TEST_F(OptionChecks, CountsAreBoundedWithTheLimitNamed) {
  const std::string dist = file("start.dist", "plant.init.target.dx = uniform 0.008 0.012\n");
  expect_refused({"sweep", "--out", "out", "--per-cell", "1000000000000", "--dist", dist, "--max-runs", "2"},
                 "--per-cell: \"1000000000000\" is not a whole number in 1 .. 100000000");
  expect_refused({"sweep", "--out", "out", "--per-cell", "18446744073709551615", "--dist", dist},
                 "--per-cell: \"18446744073709551615\" is not a whole number in 1 .. 100000000");
  // Within the flag's bound, beyond the sweep's: 660 cells times 200 000 draws.
  expect_refused({"sweep", "--out", "out", "--per-cell", "200000", "--dist", dist},
                 "660 cells times 200000 draws are more than a sweep's limit of 10^8 runs (at most 151515 draws per cell)");
  expect_refused({"sweep", "--out", "out", "--monte-carlo", "18446744073709551615", "--dist", dist, "--max-runs", "1"},
                 "--monte-carlo: \"18446744073709551615\" is not a whole number in 1 .. 100000000");
  expect_refused({"sweep", "--out", "out", "--max-runs", "100000001"}, "--max-runs: \"100000001\" is not a whole number in 1 .. 100000000");
  expect_refused({"sweep", "--out", "out", "--jobs", "1025"}, "--jobs: \"1025\" is not a whole number in 1 .. 1024");
  expect_refused({"reproduce", "--out", "out", "--draws", "151516"}, "--draws: \"151516\" is not a whole number in 1 .. 151515");
  expect_refused({"reproduce", "--out", "out", "--jobs", "2000"}, "--jobs: \"2000\" is not a whole number in 1 .. 1024");
  expect_refused({"bench", "--repeat", "2.5"}, "--repeat: \"2.5\" is not a whole number in 1 .. 1000");
}

// A large Monte Carlo design starts at once: its points are drawn per run, and the step is
// checked on the base when no run varies it.
TEST_F(OptionChecks, ALargeMonteCarloDesignStartsAtOnce) {
  const std::string dist = file("start.dist", "plant.init.target.dx = uniform 0.008 0.012\n");
  const auto start = std::chrono::steady_clock::now();
  const Result r = dualcap({"sweep", "--out", "mc", "--engine", "direct", "--monte-carlo", "10000000", "--dist", dist, "--max-runs", "1",
                            "--set", "run.end_time=0.2", "--no-figures", "--progress", "none"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 of 10000000 runs in this invocation"), std::string::npos) << r.out;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
}

TEST_F(OptionChecks, AVariableSetTwiceThroughAnAliasIsRefused) {
  expect_refused({"sweep", "--out", "out", "--grid", file("a.grid", "V_h = 0.1, 0.2\nplant.init.approach_speed = 0.1\n")},
                 "a.grid:2: plant.init.approach_speed is set already by line 1 (V_h): give it once");
  expect_refused({"sweep", "--out", "out", "--grid", file("b.grid", "controller.control.approach_speed = 0.1\nV_h = 0.1, 0.2\n")},
                 "b.grid:2: V_h sets controller.control.approach_speed, which line 1 (controller.control.approach_speed) sets "
                 "already: give it once");
  const std::string dist = file("twice.dist", "V_h = uniform 0.1 0.2\nplant.init.approach_speed = uniform 0.1 0.2\n");
  expect_refused({"sweep", "--out", "out", "--monte-carlo", "4", "--dist", dist},
                 "twice.dist:2: plant.init.approach_speed is set already by line 1 (V_h): give it once");
  expect_refused({"case", "3", "--out", "out", "--set", "V_h=0.1", "--set", "plant.init.approach_speed=0.2"},
                 "\"V_h=0.1\" and \"plant.init.approach_speed=0.2\" both set plant.init.approach_speed: give each value once");
  expect_refused({"case", "3", "--out", "out", "--set", "run.step=0.001", "--set", "run.step=0.002"},
                 "\"run.step=0.001\" and \"run.step=0.002\" both set run.step: give each value once");
  // The paper's grid varies V_h: its expansion may not be set on top.
  expect_refused({"sweep", "--out", "out", "--set", "plant.init.approach_speed=0.1"},
                 "--set plant.init.approach_speed: the sweep varies plant.init.approach_speed (as V_h)");
}

// Case 3 at 2 ms ends in escape instead of capture: the joint-rate servo is beyond its limit.
TEST_F(OptionChecks, AStepAboveTheServoLimitIsWarnedAbout) {
  const Result warned = dualcap({"case", "3", "--engine", "direct", "--out", "c", "--no-figures", "--set", "run.step=0.002", "--set",
                                 "run.end_time=0.1"});
  EXPECT_EQ(warned.exit_code, 0) << warned.err;
  EXPECT_NE(warned.err.find("warning: run.step 0.002 s is at or above the joint-rate servo's stability limit 0.0014 s"),
            std::string::npos)
      << warned.err;
  const Result quiet = dualcap({"case", "3", "--engine", "direct", "--out", "c", "--no-figures", "--set", "run.step=0.00125", "--set",
                                "run.end_time=0.1"});
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("stability limit"), std::string::npos) << quiet.err;
}

// A file-system failure reads as every other message: what, which path, why.
TEST_F(OptionChecks, AFileSystemFailureNamesTheOperationAndThePath) {
  write_text(work_.path() / "plain", "a file, not a folder\n");
  const Result r = dualcap({"case", "3", "--engine", "direct", "--out", "plain/c3", "--no-figures"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("dualcap case: error: cannot create directories plain/c3: Not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("filesystem error"), std::string::npos) << r.err;
}

// The capture system with one connection deleted: contact.tip1.x is driven by nothing.
class StrictSystem : public OptionChecks {
 protected:
  void SetUp() override {
    std::filesystem::copy(DUALCAP_CAPTURE_DIR, work_.path() / "sys", std::filesystem::copy_options::recursive);
    const auto ssd = work_.path() / "sys/SystemStructure.ssd";
    std::string text = read_text(ssd);
    const std::string connection =
        R"(<ssd:Connection startElement="plant" startConnector="tip1.x" endElement="contact" endConnector="tip1.x"/>)";
    const auto at = text.find(connection);
    ASSERT_NE(at, std::string::npos);
    text.erase(at, connection.size());
    write_text(ssd, text);
  }
};

TEST_F(StrictSystem, CaseAndSweepRefuseAnUndrivenInputUnderStrict) {
  const std::string refusal = "1 input driven by no connection, keeping the start value for the whole run: contact.tip1.x "
                              "(refused under --strict)";
  // A system that cannot be loaded as asked: exit 1, as for any system that does not load.
  expect_refused({"case", "3", "--out", "out", "--system", "sys/SystemStructure.ssd", "--strict", "--no-figures"}, refusal, 1);
  // Without --strict: the warning, and the run goes.
  const Result warned = dualcap({"case", "3", "--out", "warned", "--system", "sys/SystemStructure.ssd", "--no-figures", "--set",
                                 "run.end_time=0.2"});
  EXPECT_EQ(warned.exit_code, 0) << warned.err;
  EXPECT_NE(warned.err.find("contact.tip1.x"), std::string::npos) << warned.err;
  const Result swept = dualcap({"sweep", "--out", "out", "--system", "sys/SystemStructure.ssd", "--strict", "--max-runs", "1",
                                "--no-figures", "--progress", "none"});
  EXPECT_NE(swept.exit_code, 0) << swept.err;
  EXPECT_NE(swept.err.find(refusal), std::string::npos) << swept.err;
  EXPECT_FALSE(std::filesystem::exists(work_.path() / "out")) << "the refused sweep made its folder";
  const Result direct = dualcap({"case", "3", "--out", "out", "--engine", "direct", "--strict"});
  EXPECT_EQ(direct.exit_code, 2) << direct.err;
  EXPECT_NE(direct.err.find("--strict goes with --engine fmu"), std::string::npos) << direct.err;
}

}  // namespace
}  // namespace dualcap::edges
