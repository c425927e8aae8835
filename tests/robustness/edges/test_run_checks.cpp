// Reliability at the edges of a run, each through the `dualcap` a user runs:
//  1. a step that does not fit the run is refused (longer than the run, more steps than the
//     limit unless --force), one far outside the accuracy table's range is warned about; case's
//     --output-interval obeys simulate's rule; --refine-step no finer than --step is refused;
//  2. a component input that no connection drives is a warning, an error under --strict, and
//     `dualcap info SYSTEM` lists it;
//  3. a non-finite value in an output row ends the run naming the variable and the time, with
//     the rows before it kept;
//  4. the messages that misled, one test each.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "edge_support.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::edges {
namespace {

using master::testing::read_text;
using master::testing::ScratchDir;
using master::testing::write_text;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The numbers of column `column` of a CSV (quoted header), row by row.
std::vector<std::string> column(const std::string& csv, std::size_t index) {
  std::vector<std::string> values;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::size_t start = 0;
    for (std::size_t i = 0; i < index; ++i) start = line.find(',', start) + 1;
    values.push_back(line.substr(start, line.find(',', start) - start));
  }
  return values;
}

class RunChecks : public ::testing::Test {
 protected:
  Result dualcap(const std::vector<std::string>& arguments) {
    return run_dualcap(arguments, work_.path(), tmp_.path(), capture_.path());
  }
  void TearDown() override { EXPECT_TRUE(tmp_.empty()) << "left in TMPDIR:\n" << tmp_.listing(); }
  // A copy of the build's unpacked capture system without the connection plant.tip1.x ->
  // contact.tip1.x (the example).
  std::filesystem::path system_without_tip1_x() {
    const auto dir = work_.path() / "cut";
    std::filesystem::copy(DUALCAP_CAPTURE_DIR, dir, std::filesystem::copy_options::recursive);
    std::ifstream in(dir / "SystemStructure.ssd");
    std::string text, line;
    int removed = 0;
    while (std::getline(in, line)) {
      if (contains(line, "startConnector=\"tip1.x\" endElement=\"contact\" endConnector=\"tip1.x\"")) {
        ++removed;
        continue;
      }
      text += line + "\n";
    }
    EXPECT_EQ(removed, 1);
    write_text(dir / "SystemStructure.ssd", text);
    return dir / "SystemStructure.ssd";
  }

  ScratchDir work_{"checks-work"};
  ScratchDir tmp_{"checks-tmp"};
  ScratchDir capture_{"checks-capture"};
};

// ---- 3. steps that cannot be right

TEST_F(RunChecks, CaseRefusesAStepLongerThanTheEndTime) {
  // The issue: "no capture by the end time t = 0.000 s", exit 0.
  const Result r = dualcap({"case", "3", "--engine", "direct", "--no-figures", "--set", "run.end_time=1", "--set", "run.step=2"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "run.step 2 s is longer than run.end_time (1 s)")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(work_.path() / "case3"));
}

TEST_F(RunChecks, MoreStepsThanTheLimitAreRefusedUnlessForced) {
  const Result c = dualcap({"case", "3", "--engine", "direct", "--no-figures", "--set", "run.step=1e-9"});
  EXPECT_EQ(c.exit_code, 2) << c.err;
  EXPECT_TRUE(contains(c.err, "more than the limit of 10000000")) << c.err;
  EXPECT_TRUE(contains(c.err, "--force")) << c.err;
  const Result s = dualcap({"simulate", DUALCAP_DAHLQUIST_FMU, "--stop", "1", "--step", "1e-9"});
  EXPECT_EQ(s.exit_code, 2) << s.err;
  EXPECT_TRUE(contains(s.err, "1e+09 communication steps")) << s.err;
  const Result sweep = dualcap({"sweep", "--engine", "direct", "--set", "run.step=1e-9", "--out", "sw"});
  EXPECT_EQ(sweep.exit_code, 2) << sweep.err;
  EXPECT_TRUE(contains(sweep.err, "error: run.step 1e-09 s")) << sweep.err;
  const Result demo = dualcap({"demo", "--step", "1e-9"});
  EXPECT_EQ(demo.exit_code, 2) << demo.err;
  // Just beyond the limit, forced: it runs (1.25e7 steps of a one-line ODE, every 0.25 s recorded).
  const Result forced = dualcap({"simulate", DUALCAP_DAHLQUIST_FMU, "--stop", "0.5", "--step", "4e-8", "--output-interval", "0.25",
                                 "--force"});
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
}

TEST_F(RunChecks, SimulateRefusesAStepLongerThanTheRun) {
  const Result r = dualcap({"simulate", DUALCAP_DAHLQUIST_FMU, "--step", "5"});  // stop time 2
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--step 5 s is longer than the run from start to stop (2 s)")) << r.err;
}

TEST_F(RunChecks, AStepFarOutsideTheAccuracyTableIsWarnedAbout) {
  const Result coarse = dualcap({"case", "3", "--engine", "direct", "--no-figures", "--set", "run.step=0.01"});
  EXPECT_EQ(coarse.exit_code, 0) << coarse.err;
  EXPECT_TRUE(contains(coarse.err, "warning: run.step 0.01 s is far outside the steps")) << coarse.err;
  const Result usual = dualcap({"case", "3", "--engine", "direct", "--no-figures", "--out", "usual"});
  EXPECT_EQ(usual.exit_code, 0) << usual.err;
  EXPECT_FALSE(contains(usual.err, "warning")) << usual.err;
}

TEST_F(RunChecks, CaseOutputIntervalObeysSimulatesRule) {
  // The issue: 1.5 ms rows came out alternately 2 ms and 1 ms apart.
  const Result bad = dualcap({"case", "3", "--engine", "direct", "--no-figures", "--output-interval", "0.0015"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_TRUE(contains(bad.err, "--output-interval must be a positive integer multiple of the communication step 0.001 (got 0.0015)"))
      << bad.err;
  const Result good = dualcap({"case", "3", "--engine", "direct", "--no-figures", "--output-interval", "0.002"});
  ASSERT_EQ(good.exit_code, 0) << good.err;
  const auto times = column(read_text(work_.path() / "case3/trajectory.csv"), 0);
  ASSERT_GT(times.size(), 10u);
  for (std::size_t i = 1; i + 1 < times.size(); ++i) {
    EXPECT_NEAR(std::stod(times[i]) - std::stod(times[i - 1]), 0.002, 1e-9) << "row " << i;
  }
}

TEST_F(RunChecks, ARefineStepNoFinerThanTheStepIsRefused) {
  const Result r = dualcap({"simulate", DUALCAP_CAPTURE_SSP, "--stop", "0.1", "--step", "0.001", "--refine-while",
                            "contact.in_contact1", "--refine-step", "0.01"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--refine-step 0.01 is not finer than the communication step 0.001")) << r.err;
}

// ---- 4. undriven inputs

TEST_F(RunChecks, AnUndrivenInputIsAWarningByDefault) {
  const auto system = system_without_tip1_x();
  const Result r = dualcap({"simulate", system.string(), "--stop", "0.01", "--output", "out.csv"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "1 input driven by no connection, keeping the start value for the whole run: contact.tip1.x"))
      << r.err;
  // The intact system warns about nothing.
  const Result intact = dualcap({"simulate", DUALCAP_CAPTURE_SSP, "--stop", "0.01", "--output", "intact.csv"});
  EXPECT_EQ(intact.exit_code, 0) << intact.err;
  EXPECT_FALSE(contains(intact.err, "driven by no connection")) << intact.err;
}

TEST_F(RunChecks, AnUndrivenInputIsAnErrorUnderStrict) {
  const auto system = system_without_tip1_x();
  const Result r = dualcap({"simulate", system.string(), "--stop", "0.01", "--strict", "--output", "out.csv"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "contact.tip1.x (refused under --strict)")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(work_.path() / "out.csv"));
  const Result intact = dualcap({"simulate", DUALCAP_CAPTURE_SSP, "--stop", "0.01", "--strict", "--output", "out.csv"});
  EXPECT_EQ(intact.exit_code, 0) << intact.err;
  const Result fmu = dualcap({"simulate", DUALCAP_DAHLQUIST_FMU, "--strict"});
  EXPECT_EQ(fmu.exit_code, 2) << fmu.err;  // a system flag
}

TEST_F(RunChecks, InfoOfASystemListsItsUndrivenInputs) {
  const Result cut = dualcap({"info", system_without_tip1_x().string()});
  ASSERT_EQ(cut.exit_code, 0) << cut.err;
  EXPECT_TRUE(contains(cut.out, "undriven inputs (1)")) << cut.out;
  EXPECT_TRUE(contains(cut.out, "contact.tip1.x")) << cut.out;
  const Result intact = dualcap({"info", DUALCAP_CAPTURE_SSP});
  ASSERT_EQ(intact.exit_code, 0) << intact.err;
  EXPECT_TRUE(contains(intact.out, "undriven inputs (0)")) << intact.out;
  EXPECT_TRUE(contains(intact.out, "stepping order")) << intact.out;
}

// ---- 5. non-finite values

TEST_F(RunChecks, ANonFiniteTrajectoryValueEndsTheCaseKeepingTheRowsBefore) {
  // The issue: --set target.vx=1e200 wrote inf into trajectory.csv, exit 0. The default
  // integrator (Bogacki-Shampine) refuses that start outright: its error estimate of a 1e200 m/s
  // drift does not cancel in rounding, so the step shrinks to nothing at t = 0.
  const Result refused = dualcap({"case", "3", "--engine", "direct", "--no-figures", "--set", "plant.init.target.vx=1e200"});
  EXPECT_EQ(refused.exit_code, 1) << refused.err;
  EXPECT_TRUE(contains(refused.err, "plant integration failed at t = 0.000000 s")) << refused.err;
  // The order-4 table integrates it, and the channel that overflows ends the run.
  const Result r = dualcap({"case", "3", "--engine", "direct", "--no-figures", "--set", "plant.init.target.vx=1e200",
                            "--set", "plant.solver.order=4"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, " is inf at t = ")) << r.err;
  EXPECT_TRUE(contains(r.err, "the trajectory up to the failure is in case3/trajectory.failed.csv")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(work_.path() / "case3/trajectory.csv"));
  const std::string csv = read_text(work_.path() / "case3/trajectory.failed.csv");
  EXPECT_GE(std::count(csv.begin(), csv.end(), '\n'), 2) << csv.substr(0, 200);
  EXPECT_FALSE(contains(csv, "inf")) << "a non-finite value was written";
  EXPECT_FALSE(contains(csv, "nan"));
}

TEST_F(RunChecks, ANonFiniteOutputEndsSimulateNamingTheVariableAndTheTime) {
  const Result r = dualcap({"simulate", DUALCAP_DAHLQUIST_FMU, "--set", "x0=1e300", "--set", "k=-100", "--output", "x.csv"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "\"x\" is inf at t = 0.14")) << r.err;
  EXPECT_TRUE(contains(r.err, "the rows up to the failure are in x.failed.csv")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(work_.path() / "x.csv"));
  const std::string csv = read_text(work_.path() / "x.failed.csv");
  const auto times = column(csv, 0);
  ASSERT_FALSE(times.empty());
  EXPECT_NEAR(std::stod(times.back()), 0.13, 1e-9);  // the last finite row
  EXPECT_FALSE(contains(csv, "inf"));
}

// ---- 6. messages that misled

TEST_F(RunChecks, MessageANumberBeyondADoubleIsOutOfRangeNotNotANumber) {
  for (const std::vector<std::string>& words :
       {std::vector<std::string>{"case", "3", "--set", "base.mass=1e400"}, {"sweep", "--set", "base.mass=1e400"},
        {"simulate", DUALCAP_PLANT_FMU, "--set", "base.mass=1e400"}}) {
    const Result r = dualcap(words);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "\"1e400\" is beyond the range of a double")) << r.err;
    EXPECT_FALSE(contains(r.err, "not a number")) << r.err;
  }
}

TEST_F(RunChecks, MessageAByteOrderMarkInACsvHeaderIsAccepted) {
  write_text(work_.path() / "in.csv", "\xEF\xBB\xBFtime,real_in\n0,1\n1,2\n");
  const Result r = dualcap({"simulate", DUALCAP_FEEDTHROUGH_FMU, "--input", "in.csv", "--stop", "1", "--step", "0.5"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  write_text(work_.path() / "bom.grid", "\xEF\xBB\xBF" "controller.control.tracking_angle = 65\ncontroller.control.speed_ratio = 7\nV_h = 0.25\n");
  const Result sweep = dualcap({"sweep", "--engine", "direct", "--grid", "bom.grid", "--set", "run.end_time=0.3", "--out", "sw",
                                "--no-figures", "--progress", "none"});
  EXPECT_EQ(sweep.exit_code, 0) << sweep.err;
}

TEST_F(RunChecks, MessageAnAngleOutOfRangeIsNamedAsTheUserGaveIt) {
  const Result r = dualcap({"case", "3", "--engine", "direct", "--set", "controller.control.tracking_angle=1e308"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--set controller.control.tracking_angle=1e+308 deg is out of the range the model accepts")) << r.err;
}

TEST_F(RunChecks, MessageAStartAfterTheDefaultStopSaysWhereThatStopCameFrom) {
  const Result r = dualcap({"simulate", DUALCAP_PLANT_FMU, "--start", "100"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--start 100 is after the stop time 30 (the FMU's DefaultExperiment stopTime): give --stop too"))
      << r.err;
}

TEST_F(RunChecks, MessageJobsStatesTheBoundThatApplies) {
  for (const char* command : {"sweep", "reproduce"}) {
    const Result r = dualcap({command, "--jobs", "abc"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "--jobs: \"abc\" is not a whole number in 1 .. 1024")) << r.err;
  }
}

TEST_F(RunChecks, MessageAPlantParameterErrorIsNotBlamedOnFmi2GetReal) {
  const Result r = dualcap({"simulate", DUALCAP_CAPTURE_SSP, "--stop", "0.01", "--set", "plant.base.mass=-1"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "error: instance \"plant\" refused its parameters or start values: \"invalid parameter base.mass = -1"))
      << r.err;
}

TEST_F(RunChecks, MessageResumeTellsAMissingAndAnInvalidSweepJsonApart) {
  write_text(work_.path() / "one.grid", "controller.control.tracking_angle = 65\ncontroller.control.speed_ratio = 7\nV_h = 0.25\n");
  const std::vector<std::string> sweep{"sweep", "--engine", "direct", "--grid", "one.grid", "--set", "run.end_time=0.3", "--out", "sw",
                                       "--no-figures", "--progress", "none", "--max-runs", "1"};
  ASSERT_EQ(dualcap(sweep).exit_code, 0);
  auto resume = sweep;
  resume.push_back("--resume");
  std::filesystem::remove(work_.path() / "sw/sweep.json");
  const Result missing = dualcap(resume);
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_TRUE(contains(missing.err, "sw/sweep.json is missing")) << missing.err;
  write_text(work_.path() / "sw/sweep.json", "{ not json\n");
  const Result invalid = dualcap(resume);
  EXPECT_EQ(invalid.exit_code, 2) << invalid.err;
  EXPECT_TRUE(contains(invalid.err, "is not a sweep.json written by dualcap sweep")) << invalid.err;
  EXPECT_FALSE(contains(missing.err + invalid.err, "describes another sweep"));
}

TEST_F(RunChecks, MessageMaxRunsZeroIsRefused) {
  const Result r = dualcap({"sweep", "--engine", "direct", "--max-runs", "0", "--out", "sw"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--max-runs: \"0\" is not a whole number in 1 .. 100000000")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(work_.path() / "sw/sweep.csv"));
}

TEST_F(RunChecks, MessageASweepWhoseSystemFailsLeavesNothingThatBlocksTheFixedCommand) {
  write_text(work_.path() / "one.grid", "controller.control.tracking_angle = 65\ncontroller.control.speed_ratio = 7\nV_h = 0.25\n");
  write_text(work_.path() / "system.ssd", "not a system structure\n");
  const std::vector<std::string> sweep{"sweep", "--system", "system.ssd", "--grid", "one.grid", "--set", "run.end_time=0.3",
                                       "--out", "sw", "--no-figures", "--progress", "none"};
  const Result broken = dualcap(sweep);
  EXPECT_EQ(broken.exit_code, 1) << broken.err;
  EXPECT_FALSE(std::filesystem::exists(work_.path() / "sw/sweep.csv"));
  // Fixed: system.ssd is the build's capture system now; the very same command runs.
  std::filesystem::copy(std::filesystem::path(DUALCAP_CAPTURE_DIR) / "resources", work_.path() / "resources",
                        std::filesystem::copy_options::recursive);
  std::filesystem::copy_file(std::filesystem::path(DUALCAP_CAPTURE_DIR) / "SystemStructure.ssd", work_.path() / "system.ssd",
                             std::filesystem::copy_options::overwrite_existing);
  const Result ok = dualcap(sweep);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST_F(RunChecks, MessageReproduceRefusesAGridWithoutVhBeforeAnyRun) {
  write_text(work_.path() / "no_vh.grid", "controller.control.tracking_angle = 65, 80\ncontroller.control.speed_ratio = 7\n");
  const Result r = dualcap({"reproduce", "--grid", "no_vh.grid", "--out", "rp", "--engine", "direct"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "does not vary V_h (V_h)")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(work_.path() / "rp"));  // no sweep ran
}

}  // namespace
}  // namespace dualcap::edges
