// Bad command-line values and input tables, beyond tests/master/test_cli.cpp (which
// has: unknown option, non-numeric --stop, a missing value, a repeated flag, unknown/
// output/non-numeric --set, a non-numeric CSV cell, a zero step, an unknown --variables name):
// each one refused with exit 2, one message on stderr, nothing on stdout, and TMPDIR left
// empty. A numerical fault inside the plant's fmi2DoStep ends the run with exit 1 and a message
// that names the step, the status, the FMU's reason and the last successful time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "support/paths.hpp"
#include "support/run_process.hpp"
#include "support/scratch_dir.hpp"

namespace dualcap::robustness {
namespace {

using master::testing::ProcessResult;
using master::testing::ScratchDir;

class CliRefusals : public ::testing::Test {
 protected:
  ProcessResult dualcap(const std::vector<std::string>& arguments) {
    ++tried_;
    return master::testing::run_dualcap(arguments, temp_.path(), work_.path());
  }
  void TearDown() override {
    EXPECT_TRUE(temp_.empty()) << "left in TMPDIR:\n" << temp_.listing();
    std::printf("[ refusals ] %d inputs tried\n", tried_);
  }
  std::string csv(const char* name, const char* text) {
    const auto file = work_.path() / name;
    master::testing::write_text(file, text);
    return file.string();
  }
  void expect_usage_error(const std::vector<std::string>& arguments, const std::string& message) {
    SCOPED_TRACE(arguments.back());
    const auto result = dualcap(arguments);
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find(message), std::string::npos) << "expected: " << message << "\ngot: " << result.err;
    EXPECT_LE(std::count(result.err.begin(), result.err.end(), '\n'), 2) << result.err;  // message (+ usage hint)
    EXPECT_TRUE(result.out.empty()) << result.out;
  }

  ScratchDir work_{"robust-cli"};
  ScratchDir temp_{"robust-cli-tmp"};
  int tried_ = 0;
};

std::string fmu(const char* name) { return master::testing::test_fmu(name).string(); }

TEST_F(CliRefusals, BadTimesAndNumbers) {
  const std::string d = fmu("dahlquist.fmu");
  const std::string e = "dualcap simulate: error: ";
  expect_usage_error({"simulate", d, "--step", "-0.1"}, e + "communication step must be finite and > 0 (got -0.1)");
  expect_usage_error({"simulate", d, "--start", "1", "--stop", "0.5"},
                     e + "stop time must be not before the start time 1 (got 0.5)");
  expect_usage_error({"simulate", d, "--stop", "nan"}, e + "--stop: \"nan\" is not a finite number");
  expect_usage_error({"simulate", d, "--start", "NaN"}, e + "--start: \"NaN\" is not a finite number");
  expect_usage_error({"simulate", d, "--stop", "inf"}, e + "--stop: \"inf\" is not a finite number");
  // A number beyond a double's range is called that, not "not a number".
  expect_usage_error({"simulate", d, "--stop", "1e400"}, e + "--stop: \"1e400\" is beyond the range of a double");
  expect_usage_error({"simulate", d, "--step", "-inf"}, e + "--step: \"-inf\" is not a finite number");
  // Far fewer steps than the grid's 1e12 guard are refused, unless --force.
  expect_usage_error({"simulate", d, "--step", "1e-300", "--stop", "1"},
                     e + "--step 1e-300 s over the run from start to stop (1 s) is");
  expect_usage_error({"simulate", d, "--step", "1e-300", "--stop", "1", "--force"},
                     e + "communication step must be at most 1e12 steps from start to stop (got 1e-300)");
  expect_usage_error({"simulate", d, "--output-interval", "-1"},
                     e + "output interval must be a positive integer multiple of the communication step");
  expect_usage_error({"simulate", d, "--output-interval", "0.015"},
                     e + "output interval must be a positive integer multiple of the communication step");
}

TEST_F(CliRefusals, BadStartValues) {
  const std::string d = fmu("dahlquist.fmu");
  const std::string e = "dualcap simulate: error: --set";
  expect_usage_error({"simulate", d, "--set", "k=nan"}, e + " k: \"nan\" is not a number (Real)");
  expect_usage_error({"simulate", d, "--set", "k=NAN"}, e + " k: \"NAN\" is not a number (Real)");
  expect_usage_error({"simulate", d, "--set", "k=1e400"}, e + " k: \"1e400\" is beyond the range of a double");
  expect_usage_error({"simulate", d, "--set", "k="}, e + " k: \"\" is not a number (Real)");
  expect_usage_error({"simulate", d, "--set", "k"}, e + ": \"k\" is not NAME=VALUE");
  expect_usage_error({"simulate", d, "--set", "=1"}, e + ": \"=1\" is not NAME=VALUE");
  expect_usage_error({"simulate", d, "--set", "no.such.variable=1"},
                     e + " no.such.variable: no variable named \"no.such.variable\" in model \"Dahlquist\"");
}

TEST_F(CliRefusals, BadInputTables) {
  const std::string f = fmu("feedthrough.fmu");
  struct Case {
    const char* name;
    const char* text;
    std::string message;
  };
  const std::vector<Case> cases{
      {"decreasing.csv", "time,real_in\n0,1\n0.5,2\n0.2,3\n", ":4: time 0.2 is before the previous row's 0.5"},
      {"header_only.csv", "time,real_in\n", ":1: no data rows after the header"},
      {"empty.csv", "", ":0: empty file: expected a header"},
      {"twice.csv", "time,real_in,real_in\n0,1,1\n", ":1: column \"real_in\" appears twice"},
      {"nan_cell.csv", "time,real_in\n0,nan\n", ":2: column \"real_in\": \"nan\" is not a finite number"},
      {"nan_time.csv", "time,real_in\nnan,1\n", ":2: time \"nan\" is not a finite number"},
      {"extra_cell.csv", "time,real_in\n0,1,2\n", ":2: 3 cells, expected 2 as in the header"},
      {"open_quote.csv", "time,\"real_in\n0,1\n", ":1: unterminated quote"},
      {"unknown.csv", "time,nosuch\n0,1\n", ":1: column \"nosuch\": no such variable in model \"Feedthrough\""},
      {"fraction.csv", "time,int_in\n0,1.5\n", ":2: column \"int_in\": \"1.5\" is not a 32-bit integer"},
      {"string.csv", "time,string_in\n0,a\n", ":1: column \"string_in\" is a String input"},
  };
  for (const auto& c : cases) {
    const std::string file = csv(c.name, c.text);
    expect_usage_error({"simulate", f, "--input", file}, file + c.message);
  }
  expect_usage_error({"simulate", f, "--input", (std::filesystem::path(csv("x", "")).parent_path() / "missing.csv").string()},
                     "missing.csv: cannot read the file");
}

// `dualcap simulate DualArmPlant.fmu --set solver.max_steps=1`: the integrator runs out of its
// budget inside the first step.
TEST_F(CliRefusals, AnIntegratorFailureEndsTheRunWithOneMessageAndExit1) {
  const auto out = work_.path() / "plant.csv";
  const auto result = dualcap({"simulate", DUALCAP_PLANT_FMU, "--set", "solver.max_steps=1", "--stop", "0.1",
                               "--output", out.string()});
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("dualcap simulate: error: instance \"DualArmPlant\": fmi2DoStep(t=0, h=0.001) returned "
                            "fmi2Discard: \""),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find("logged no message"), std::string::npos) << "the reason is lost: " << result.err;
  EXPECT_NE(result.err.find("mxstep steps taken"), std::string::npos) << "the integrator's reason:\n" << result.err;
  EXPECT_NE(result.err.find("; last successful time "), std::string::npos) << result.err;
  // The error line, and the FMU's own discard message as the master logs it when it arrives.
  EXPECT_LE(std::count(result.err.begin(), result.err.end(), '\n'), 2) << result.err;
  // The rows before the failure are kept beside the output: the header and the initial point.
  EXPECT_NE(result.err.find("the rows up to the failure are in " + (work_.path() / "plant.failed.csv").string()), std::string::npos)
      << result.err;
  const auto rows = master::testing::read_text(work_.path() / "plant.failed.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 2) << rows;
}

TEST_F(CliRefusals, ANonFiniteTorqueEndsTheRunWithExit1) {
  const auto result = dualcap({"simulate", DUALCAP_PLANT_FMU, "--set", "arm1.tau[1]=inf", "--stop", "0.1",
                               "--output", (work_.path() / "inf.csv").string()});
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("fmi2DoStep(t=0, h=0.001) returned fmi2Discard: \""), std::string::npos) << result.err;
  EXPECT_LE(std::count(result.err.begin(), result.err.end(), '\n'), 2) << result.err;
}

}  // namespace
}  // namespace dualcap::robustness
