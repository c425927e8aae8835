// An FMU that ends the process inside fmi2DoStep (CrashingContact: exit(0), SIGSEGV, SIGABRT):
// dualcap says which FMU, which instance and which call, exits non-zero (1 for an exit, the
// signal's status for a crash), and leaves neither the unpacked FMUs in TMPDIR nor a result
// temporary (.NAME.partXXXXXX) beside the output. A threaded sweep's report points to --isolate;
// an isolated sweep records the child's report in the run's error and carries on.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <cstdlib>
#include <ostream>
#include <string>
#include <vector>

#include "support.hpp"

using namespace dualcap::sweep;
using support::ScratchDir;

namespace {

constexpr const char* kExitReport = "dualcap: error: FMU CrashingContact (instance \"contact\") called exit(0) inside fmi2DoStep";
constexpr const char* kIsolateAdvice = "run the sweep with --isolate to keep going past a crashing FMU";

class DyingFmu : public ::testing::Test {
 protected:
  void SetUp() override {
    // The crashes' default disposition dumps core: not into the test's folders.
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
  }
  support::ProcessResult dualcap(const std::vector<std::string>& arguments) {
    // A sanitizer build would turn the SIGSEGV into its own report and exit status 1.
    const char* asan = std::getenv("ASAN_OPTIONS");
    const std::string asan_options = std::string(asan ? asan : "") + (asan && *asan ? ":" : "") + "handle_segv=0";
    return support::run_process(DUALCAP_EXE, arguments, work_.path(),
                                {{"TMPDIR", tmp_.path().string()}, {"ASAN_OPTIONS", asan_options}});
  }
  // `simulate` of the crash system writing keep.csv, with contact.friction = `friction`.
  support::ProcessResult simulate(const char* friction) {
    support::write_text(work_ / "keep.csv", "precious\n");
    return dualcap({"simulate", DUALCAP_CRASH_SYSTEM, "--stop", "0.3", "--set",
                    std::string("contact.contact.friction=") + friction, "--output", "keep.csv"});
  }
  void expect_clean(const support::ProcessResult& r) {
    EXPECT_TRUE(std::filesystem::is_empty(tmp_.path())) << "unpacked FMUs left in TMPDIR\n" << r.err;
    for (const auto& entry : std::filesystem::directory_iterator(work_.path())) {
      EXPECT_EQ(entry.path().filename().string().find(".part"), std::string::npos) << entry.path() << " left behind";
    }
  }

  ScratchDir work_{"dying"};
  ScratchDir tmp_{"dying-tmp"};
};

TEST_F(DyingFmu, AnExitInsideDoStepIsReportedAndFailsTheRun) {
  const auto r = simulate("0.669");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string report = std::string(kExitReport) + ": the run did not finish; its temporary files are removed\n";
  EXPECT_NE(r.err.find(report), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(kIsolateAdvice), std::string::npos) << "simulate is not a sweep: " << r.err;
  EXPECT_EQ(support::read_text(work_ / "keep.csv"), "precious\n");
  expect_clean(r);
}

struct Crash {
  const char* friction;
  int signal;
  const char* words;
};
void PrintTo(const Crash& crash, std::ostream* os) { *os << "contact.friction = " << crash.friction; }

class CrashingFmu : public DyingFmu, public ::testing::WithParamInterface<Crash> {};

TEST_P(CrashingFmu, IsNamedWithItsCallAndEndsByItsSignal) {
  const auto r = simulate(GetParam().friction);
  EXPECT_EQ(r.exit_code, 128 + GetParam().signal) << r.err;
  EXPECT_NE(r.err.find(std::string("dualcap: error: FMU CrashingContact (instance \"contact\") crashed inside fmi2DoStep (") +
                       GetParam().words + "); its temporary files are removed\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(support::read_text(work_ / "keep.csv"), "precious\n");
  expect_clean(r);
}

INSTANTIATE_TEST_SUITE_P(SegfaultAndAbort, CrashingFmu,
                         ::testing::Values(Crash{"0.666", SIGSEGV, "SIGSEGV, an invalid memory access"},
                                           Crash{"0.667", SIGABRT, "SIGABRT, abort()"}),
                         [](const ::testing::TestParamInfo<Crash>& info) {
                           return info.param.signal == SIGSEGV ? "SIGSEGV" : "SIGABRT";
                         });

TEST_F(DyingFmu, AThreadedSweepSaysToUseIsolate) {
  for (const char* friction : {"0.666", "0.669"}) {
    support::write_text(work_ / "crash.grid", std::string("contact.contact.friction = 0.1, ") + friction + "\n");
    const auto r = dualcap({"sweep", "--jobs", "1", "--system", DUALCAP_CRASH_SYSTEM, "--grid", "crash.grid", "--set",
                            "run.end_time=0.3", "--out", std::string("out-") + friction, "--no-figures", "--progress", "none"});
    EXPECT_EQ(r.exit_code, std::string(friction) == "0.666" ? 128 + SIGSEGV : 1) << r.err;
    EXPECT_NE(r.err.find("FMU CrashingContact (instance \"contact\")"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(std::string("; ") + kIsolateAdvice + "\n"), std::string::npos) << r.err;
    expect_clean(r);
  }
}

TEST_F(DyingFmu, AnIsolatedSweepRecordsTheChildsReportAndGoesOn) {
  support::write_text(work_ / "crash.grid", "contact.contact.friction = 0.1, 0.669, 0.666\n");
  const auto r = dualcap({"sweep", "--isolate", "--jobs", "2", "--system", DUALCAP_CRASH_SYSTEM, "--grid", "crash.grid", "--set",
                          "run.end_time=0.3", "--out", "out", "--no-figures", "--progress", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find(kIsolateAdvice), std::string::npos) << "already isolated: " << r.err;
  const auto lines = support::lines_of(support::read_text(work_ / "out/sweep.csv"));
  ASSERT_EQ(lines.size(), 4u);
  const auto error_of = [&](std::size_t run) {
    const auto fields = support::csv_fields(lines[run + 1]);
    return fields[fields.size() - 2];
  };
  // csv_fields drops every quote, also the doubled ones inside a field.
  const auto unquoted = [](std::string text) {
    std::erase(text, '"');
    return text;
  };
  EXPECT_EQ(error_of(1).rfind(unquoted(std::string("child exited with status 1: ") + kExitReport), 0), 0u) << error_of(1);
  EXPECT_EQ(error_of(2).rfind(unquoted("child killed by signal 11 (SIGSEGV): dualcap: error: FMU CrashingContact (instance "
                                       "\"contact\") crashed inside fmi2DoStep"),
                              0),
            0u)
      << error_of(2);
  EXPECT_TRUE(std::filesystem::is_empty(tmp_.path()));
}

}  // namespace
