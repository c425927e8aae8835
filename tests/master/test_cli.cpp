// `dualcap` end to end, as a user runs it: info, simulate with --input/--set/--output/
// --variables/--output-interval, the exact CSV, usage errors (exit 2), run failures (exit 1),
// and Ctrl-C. TMPDIR points at a fresh directory that must be empty afterwards.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../support/mat_check.hpp"
#include "support/paths.hpp"
#include "support/run_process.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_edits.hpp"

namespace dualcap::master {
namespace {

using testing::ProcessResult;
using testing::ScratchDir;

class Cli : public ::testing::Test {
 protected:
  ProcessResult dualcap(const std::vector<std::string>& arguments) {
    return testing::run_dualcap(arguments, temp_.path(), work_.path());
  }
  void TearDown() override { EXPECT_TRUE(temp_.empty()) << "left in TMPDIR:\n" << temp_.listing(); }
  std::filesystem::path work(const char* name) const { return work_.path() / name; }

  ScratchDir work_{"cli"};
  ScratchDir temp_{"cli-tmp"};
};

std::string fmu(const char* name) { return testing::test_fmu(name).string(); }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> result;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) result.push_back(cell);
  return result;
}

using testing::shortest_text;

TEST_F(Cli, WithoutACommandPrintsUsageAndExits2) {
  const auto none = dualcap({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("usage: dualcap COMMAND"), std::string::npos);
  const auto help = dualcap({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("  info "), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("  simulate "), std::string::npos) << help.out;
  const auto unknown = dualcap({"simulat"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err, "dualcap: error: unknown command \"simulat\" (run 'dualcap --help')\n");
}

TEST_F(Cli, EachCommandHasHelpListingItsFlags) {
  const auto help = dualcap({"simulate", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(help.err.empty());
  for (const char* flag : {"--start T", "--stop T", "--step H", "--output-interval H", "--set NAME=VALUE", "--input FILE.csv",
                           "--output FILE.csv", "--variables NAME...", "--log-level LEVEL", "--help"}) {
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag << " missing from:\n" << help.out;
  }
  EXPECT_EQ(dualcap({"info", "-h"}).exit_code, 0);
}

TEST_F(Cli, InfoListsVariablesCapabilitiesAndTheDefaultExperiment) {
  const auto result = dualcap({"info", fmu("feedthrough.fmu")});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;
  const auto& out = result.out;
  for (const char* expected : {"model         Feedthrough", "GUID          {5f0c8a4e-2b1d-4c7e-9a01-d4a1c0151003}",
                               "modelIdentifier                         feedthrough",
                               "canHandleVariableCommunicationStepSize  false", "stopTime   1", "stepSize   0.1",
                               "variables (12):", "real_offset"}) {
    EXPECT_NE(out.find(expected), std::string::npos) << expected << " missing from:\n" << out;
  }
  // One row per variable: name, vr, type, causality, variability, initial, start, unit.
  std::map<std::string, std::vector<std::string>> rows;
  for (const auto& line : lines(out)) {
    std::istringstream words(line);
    std::vector<std::string> w{std::istream_iterator<std::string>(words), {}};
    if (!w.empty()) rows.emplace(w[0], w);  // the first row of that name: the variables table
  }
  EXPECT_EQ(rows["enum_in"], (std::vector<std::string>{"enum_in", "2", "Enumeration", "input", "discrete", "-", "1", "-"}));
  EXPECT_EQ(rows["string_in"], (std::vector<std::string>{"string_in", "0", "String", "input", "discrete", "-", "\"\"", "-"}));
  EXPECT_EQ(rows["real_out"], (std::vector<std::string>{"real_out", "1", "Real", "output", "continuous", "calculated", "-", "V"}));
  EXPECT_NE(out.find("  real_out    <-  real_in\n"), std::string::npos) << out;
}

TEST_F(Cli, SimulateWritesTheCrossCheckCsv) {
  const auto out = work("dahlquist.csv");
  const auto result = dualcap({"simulate", fmu("dahlquist.fmu"), "--set", "k=2", "--stop", "1", "--step", "0.1",
                               "--output", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(result.out.empty());
  EXPECT_TRUE(result.err.empty()) << result.err;
  const auto rows = lines(testing::read_text(out));
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_EQ(rows[0], "\"time\",\"x\"");
  for (std::size_t n = 1; n < rows.size(); ++n) {
    const auto c = cells(rows[n]);
    ASSERT_EQ(c.size(), 2u) << rows[n];
    const double t = n == rows.size() - 1 ? 1.0 : static_cast<double>(n - 1) * 0.1;
    EXPECT_EQ(c[0], shortest_text(t));
    const double x = std::strtod(c[1].c_str(), nullptr);
    EXPECT_EQ(c[1], shortest_text(x)) << "not the shortest round-trip text";
    // The FMU's RK4 at z = -k h = -0.2 multiplies x by R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 per step.
    const double z = -0.2;
    const double amplification = 1 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24;
    EXPECT_NEAR(x, std::pow(amplification, static_cast<double>(n - 1)), 1e-14) << "t = " << t;
    EXPECT_NEAR(x, std::exp(-2.0 * t), 1e-5) << "t = " << t;
  }
}

TEST_F(Cli, SimulateDrivesInputsFromACsvAndAppliesStartValues) {
  const auto inputs = work("inputs.csv");
  testing::write_text(inputs,
                      "\"time\",\"real_in\",\"int_in\",\"bool_in\",\"enum_in\"\n"
                      "0,0,0,0,1\n"
                      "0.5,1,5,1,3\n"
                      "1,2,7,0,2\n");
  const auto out = work("ft.csv");
  const auto result = dualcap({"simulate", fmu("feedthrough.fmu"), "--input", inputs.string(), "--set", "real_offset=0.5",
                               "--set", "string_in=say \"hi\", ok", "--stop", "1", "--step", "0.25", "--output", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // Inputs sampled at t_n (Reals linear, the others held) appear at t_{n+1}.
  EXPECT_EQ(testing::read_text(out),
            "\"time\",\"real_out\",\"int_out\",\"bool_out\",\"string_out\",\"enum_out\"\n"
            "0,0.5,0,0,\"say \"\"hi\"\", ok\",1\n"
            "0.25,0.5,0,0,\"say \"\"hi\"\", ok\",1\n"
            "0.5,1,0,0,\"say \"\"hi\"\", ok\",1\n"
            "0.75,1.5,5,1,\"say \"\"hi\"\", ok\",3\n"
            "1,2,5,1,\"say \"\"hi\"\", ok\",3\n");
}

TEST_F(Cli, SimulateRecordsTheChosenVariablesAtTheOutputInterval) {
  const auto out = work("chosen.csv");
  const auto result = dualcap({"simulate", fmu("feedthrough.fmu"), "--variables", "real_out", "resource_text", "real_offset",
                               "--set", "real_offset=-2", "--output-interval", "0.5", "--output", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(testing::read_text(out),
            "\"time\",\"real_out\",\"resource_text\",\"real_offset\"\n"
            "0,-2,\"hello from the resources folder\",-2\n"
            "0.5,-2,\"hello from the resources folder\",-2\n"
            "1,-2,\"hello from the resources folder\",-2\n");
}

TEST_F(Cli, SimulateWritesToStandardOutputByDefault) {
  const auto result = dualcap({"simulate", fmu("dahlquist.fmu"), "--stop", "0.02"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto rows = lines(result.out);
  ASSERT_EQ(rows.size(), 4u) << result.out;  // DefaultExperiment step 0.01
  EXPECT_EQ(rows[0], "\"time\",\"x\"");
  EXPECT_EQ(rows[3].substr(0, 5), "0.02,");
}

TEST_F(Cli, DebugLoggingShowsTheFmuMessagesWithTheInstanceName) {
  const auto result = dualcap({"simulate", fmu("dahlquist.fmu"), "--stop", "0.01", "--log-level", "debug",
                               "--output", work("o.csv").string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("dualcap: [info] dahlquist: logEvents: instantiated with resources at "), std::string::npos)
      << result.err;
}

TEST_F(Cli, ADiscardedStepEndsTheRunWithExit1AndKeepsTheResultsSoFar) {
  const auto out = work("discard.csv");
  const auto result = dualcap({"simulate", fmu("discard.fmu"), "--output", out.string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("dualcap simulate: error: instance \"discard\": fmi2DoStep(t=0.5, h="), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("returned fmi2Discard: \"cannot step past t_discard = 0.5"), std::string::npos) << result.err;
  // The rows up to the failure, beside the output (which a failed run never replaces).
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto rows = lines(testing::read_text(work("discard.failed.csv")));
  ASSERT_EQ(rows.size(), 7u);  // header + 0, 0.1, ..., 0.5
  EXPECT_EQ(cells(rows.back())[0], "0.5");
}

struct UsageCase {
  std::vector<std::string> arguments;
  std::string message;
};

TEST_F(Cli, BadArgumentsGiveOneClearMessageAndExit2) {
  const auto bad_csv = work("bad.csv");
  testing::write_text(bad_csv, "time,real_in\n0,1\n0.5,one\n");
  const std::vector<UsageCase> cases{
      {{"simulate"}, "dualcap simulate: error: missing FILE.fmu|FILE.ssd|FILE.ssp\n"},
      {{"simulate", fmu("dahlquist.fmu"), "--stpo", "1"}, "dualcap simulate: error: unknown option \"--stpo\"\n"},
      {{"simulate", fmu("dahlquist.fmu"), "--stop", "soon"}, "dualcap simulate: error: --stop: \"soon\" is not a finite number\n"},
      {{"simulate", fmu("dahlquist.fmu"), "--stop"}, "dualcap simulate: error: --stop needs a value (T)\n"},
      {{"simulate", fmu("dahlquist.fmu"), "--stop", "1", "--stop", "2"}, "dualcap simulate: error: --stop given more than once\n"},
      {{"simulate", fmu("dahlquist.fmu"), "--log-level", "loud"},
       "dualcap simulate: error: --log-level: \"loud\" is not error, warning, info or debug\n"},
      {{"simulate", fmu("dahlquist.fmu"), "--set", "kk=2"},
       "dualcap simulate: error: --set kk: no variable named \"kk\" in model \"Dahlquist\"\n"},
      {{"simulate", fmu("dahlquist.fmu"), "--set", "x=2"}, "dualcap simulate: error: --set x: cannot set \"x\", it is an output"},
      {{"simulate", fmu("dahlquist.fmu"), "--set", "k=fast"}, "dualcap simulate: error: --set k: \"fast\" is not a number (Real)\n"},
      {{"simulate", fmu("feedthrough.fmu"), "--input", bad_csv.string()},
       "dualcap simulate: error: " + bad_csv.string() + ":3: column \"real_in\": \"one\" is not a finite number\n"},
      {{"simulate", fmu("feedthrough.fmu"), "--stop", "1.05"},
       "dualcap simulate: error: stop time 1.05 is not start + n * step (start 0, step 0.1) and the last step cannot be shortened"},
      {{"simulate", fmu("dahlquist.fmu"), "--step", "0"},
       "dualcap simulate: error: communication step must be finite and > 0 (got 0)\n"},
      {{"simulate", fmu("dahlquist.fmu"), "--variables", "y"},
       "dualcap simulate: error: --variables: no variable named \"y\" in model \"Dahlquist\"\n"},
      {{"simulate", fmu("dahlquist.fmu"), "--algorithm", "jacobi"},
       "dualcap simulate: error: --algorithm applies to systems (.ssd/.ssp), not to a single FMU\n"},
      {{"info", fmu("dahlquist.fmu"), "extra"}, "dualcap info: error: unexpected operand \"extra\"\n"},
  };
  for (const auto& c : cases) {
    const auto result = dualcap(c.arguments);
    EXPECT_EQ(result.exit_code, 2) << c.arguments.back() << "\n" << result.err;
    EXPECT_NE(result.err.find(c.message), std::string::npos) << "expected: " << c.message << "\ngot: " << result.err;
    EXPECT_LE(std::count(result.err.begin(), result.err.end(), '\n'), 2) << result.err;  // message (+ usage hint)
    EXPECT_TRUE(result.out.empty()) << result.out;
  }
}

TEST_F(Cli, CtrlCDuringARunRemovesTheTemporaryDirectory) {
  // 1e9 steps: far longer than the test waits.
  const int pid = testing::start_dualcap({"simulate", fmu("dahlquist.fmu"), "--stop", "1000", "--step", "1e-6",
                                          "--output-interval", "1", "--output", work("long.csv").string(), "--force"},
                                         temp_.path(), work_.path());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (temp_.empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_FALSE(temp_.empty()) << "the run never unpacked its FMU";
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // well into the stepping loop
  kill(pid, SIGINT);
  const auto result = testing::finish_dualcap(pid, work_.path());
  EXPECT_EQ(result.exit_code, 128 + SIGINT) << result.err;  // ended by the re-raised signal
  // The unfinished results file was a temporary, removed with the FMU.
  EXPECT_FALSE(std::filesystem::exists(work("long.csv")));
  for (const auto& entry : std::filesystem::directory_iterator(work_.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".long.csv.part"), std::string::npos) << entry.path();
  }
  // TearDown checks that TMPDIR is empty.
}


TEST_F(Cli, SimulateWritesAMatFileWithTheCsvsColumns) {
  if (!dualcap::testing::python_has_scipy()) GTEST_SKIP() << "/usr/bin/python3 has no scipy (python3-scipy)";
  const auto csv = work("out.csv");
  const auto mat = work("out.mat");
  for (const auto& out : {csv, mat}) {
    const auto result = dualcap({"simulate", fmu("dahlquist.fmu"), "--set", "k=2", "--stop", "1", "--step", "0.1",
                                 "--output", out.string()});
    ASSERT_EQ(result.exit_code, 0) << result.err;
  }
  EXPECT_EQ(dualcap::testing::run_python(dualcap::testing::kCompareMatWithCsv, {mat, csv}), "same 11 x 2\n");
}

}  // namespace
}  // namespace dualcap::master
