// `dualcap sweep --isolate`: a run whose FMU segfaults, aborts or hangs fails alone (status
// failed, the signal or the timeout as its error), the sweep carries on, healthy runs give the
// same rows as without --isolate on both engines, --resume continues, nothing is left in TMPDIR.
// The crashing unit is tests/robustness/crashing_contact (test only).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "support.hpp"

using namespace dualcap::sweep;
using support::ScratchDir;

namespace {

// CrashingContact's contact.friction values (crashing_contact.hpp).
constexpr const char* kCrashGrid = "contact.contact.friction = 0.1, 0.666, 0.667, 0.2\n";  // run 1 SIGSEGV, run 2 SIGABRT
constexpr const char* kHealthyGrid = "contact.contact.friction = 0.1, 0.2\n";             // runs 0 and 3 of kCrashGrid

class SweepIsolation : public ::testing::Test {
 protected:
  // Every dualcap gets this TMPDIR, which must be empty again after each command.
  support::ProcessResult sweep(std::vector<std::string> arguments) {
    arguments.insert(arguments.begin(), "sweep");
    for (const char* quiet : {"--no-figures", "--progress"}) arguments.emplace_back(quiet);
    arguments.emplace_back("none");
    // A sanitizer build would turn the SIGSEGV into its own report and exit status 1.
    const char* asan = std::getenv("ASAN_OPTIONS");
    std::string asan_options = std::string(asan ? asan : "") + (asan && *asan ? ":" : "") + "handle_segv=0";
    auto r = support::run_process(DUALCAP_EXE, arguments, work_.path(),
                                  {{"TMPDIR", tmp_.path().string()}, {"ASAN_OPTIONS", asan_options}});
    EXPECT_TRUE(std::filesystem::is_empty(tmp_.path())) << "left in TMPDIR after dualcap " << arguments[1];
    return r;
  }
  std::string grid(const std::string& name, const std::string& text) {
    support::write_text(work_ / name, text);
    return (work_ / name).string();
  }
  std::vector<std::vector<std::string>> rows(const std::string& dir) {
    std::vector<std::vector<std::string>> out;
    const auto lines = support::lines_of(support::read_text(work_ / (dir + "/sweep.csv")));
    for (std::size_t i = 1; i < lines.size(); ++i) out.push_back(support::csv_fields(lines[i]));
    return out;
  }
  std::string table(const std::string& dir) { return support::without_wall_time(support::read_text(work_ / (dir + "/sweep.csv"))); }
  // A row's columns but run_id and wall_time: the result of the run.
  static std::vector<std::string> result(const std::vector<std::string>& row) { return {row.begin() + 1, row.end() - 1}; }
  static const std::string& status(const std::vector<std::string>& row) { return row[row.size() - 3]; }
  static const std::string& error(const std::vector<std::string>& row) { return row[row.size() - 2]; }

  ScratchDir work_{"isolate"};
  ScratchDir tmp_{"isolate-tmp"};
  const std::vector<std::string> short_runs_{"--set", "run.end_time=0.3"};
};

TEST_F(SweepIsolation, CrashingRunsFailAloneAndTheOthersMatchTheUnisolatedSweep) {
  const std::string crash_grid = grid("crash.grid", kCrashGrid);
  std::vector<std::string> args{"--isolate", "--jobs", "2", "--system", DUALCAP_CRASH_SYSTEM, "--grid", crash_grid, "--out", "crash"};
  args.insert(args.end(), short_runs_.begin(), short_runs_.end());
  const auto r = sweep(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 of 4 runs in this invocation (2 failed)"), std::string::npos) << r.out;
  const auto crashed = rows("crash");
  ASSERT_EQ(crashed.size(), 4u);
  EXPECT_EQ(status(crashed[0]), "ok");
  EXPECT_EQ(status(crashed[1]), "failed");
  EXPECT_EQ(error(crashed[1]).rfind("child killed by signal 11 (SIGSEGV)", 0), 0u) << error(crashed[1]);
  EXPECT_EQ(status(crashed[2]), "failed");
  EXPECT_EQ(error(crashed[2]).rfind("child killed by signal 6 (SIGABRT)", 0), 0u) << error(crashed[2]);
  EXPECT_EQ(status(crashed[3]), "ok");
  // The child's own words reach the parent's stderr under its run id.
  EXPECT_NE(r.err.find("run 1: CrashingContact: writing through a null pointer\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run 2: CrashingContact: calling abort()\n"), std::string::npos) << r.err;

  // The healthy runs, in-process (threads), give the same rows.
  args = {"--jobs", "1", "--system", DUALCAP_CRASH_SYSTEM, "--grid", grid("healthy.grid", kHealthyGrid), "--out", "threads"};
  args.insert(args.end(), short_runs_.begin(), short_runs_.end());
  const auto t = sweep(args);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto threads = rows("threads");
  ASSERT_EQ(threads.size(), 2u);
  EXPECT_EQ(result(threads[0]), result(crashed[0]));
  EXPECT_EQ(result(threads[1]), result(crashed[3]));

  // Interrupted by --max-runs after the crash, finished by --resume: the same table.
  args = {"--isolate", "--jobs", "1", "--system", DUALCAP_CRASH_SYSTEM, "--grid", crash_grid, "--out", "resumed"};
  args.insert(args.end(), short_runs_.begin(), short_runs_.end());
  std::vector<std::string> first = args;
  first.insert(first.end(), {"--max-runs", "2"});
  ASSERT_EQ(sweep(first).exit_code, 0);
  EXPECT_EQ(rows("resumed").size(), 2u);
  args.emplace_back("--resume");
  const auto resumed = sweep(args);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("2 of 4 runs in this invocation (1 failed), 2 already done"), std::string::npos) << resumed.out;
  EXPECT_EQ(table("resumed"), table("crash"));
}

TEST_F(SweepIsolation, HealthyRunsGiveTheSameTableWithAndWithoutIsolateOnBothEngines) {
  const std::string small = grid("small.grid", support::kSmallGrid);
  for (const char* engine : {"fmu", "direct"}) {
    for (const bool isolate : {false, true}) {
      std::vector<std::string> args{"--engine", engine, "--jobs", "2", "--grid", small, "--set", "run.end_time=0.3", "--out",
                                    std::string(engine) + (isolate ? "-isolated" : "-threads")};
      if (isolate) args.emplace_back("--isolate");
      const auto r = sweep(args);
      ASSERT_EQ(r.exit_code, 0) << engine << (isolate ? " --isolate: " : ": ") << r.err;
    }
    const std::string threads = table(std::string(engine) + "-threads");
    EXPECT_EQ(support::lines_of(threads).size(), 9u);
    EXPECT_EQ(table(std::string(engine) + "-isolated"), threads) << engine;
  }
}

TEST_F(SweepIsolation, AHangingChildIsKilledAfterTheTimeoutAndItsRunFails) {
  std::vector<std::string> args{"--isolate", "--child-timeout", "1", "--system", DUALCAP_CRASH_SYSTEM, "--grid",
                                grid("hang.grid", "contact.contact.friction = 0.668, 0.1\n"), "--out", "hang"};
  args.insert(args.end(), short_runs_.begin(), short_runs_.end());
  const auto r = sweep(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto table = rows("hang");
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(status(table[0]), "failed");
  EXPECT_EQ(error(table[0]), "child timed out after 1 s (killed)");
  EXPECT_EQ(status(table[1]), "ok");
}

TEST_F(SweepIsolation, AChildThatCannotMakeItsEngineStopsTheSweepLikeAWorkerThread) {
  support::write_text(work_ / "broken.ssd", "not a system structure\n");
  const std::string small = grid("small.grid", support::kSmallGrid);
  const auto threads = sweep({"--system", "broken.ssd", "--grid", small, "--out", "threads"});
  const auto isolated = sweep({"--isolate", "--system", "broken.ssd", "--grid", small, "--out", "isolated"});
  EXPECT_EQ(threads.exit_code, 1) << threads.err;
  EXPECT_EQ(isolated.exit_code, 1) << isolated.err;
  EXPECT_NE(isolated.err.find("broken.ssd"), std::string::npos) << isolated.err;
  // No header-only sweep.csv (nor sweep.json) that would refuse the fixed command.
  EXPECT_FALSE(std::filesystem::exists(work_ / "isolated/sweep.csv"));
  EXPECT_FALSE(std::filesystem::exists(work_ / "threads/sweep.csv"));
  EXPECT_FALSE(std::filesystem::exists(work_ / "isolated/sweep.json"));
}

TEST_F(SweepIsolation, ChildTimeoutNeedsIsolateAndTheHelpDescribesBoth) {
  const auto r = sweep({"--child-timeout", "5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--child-timeout goes with --isolate"), std::string::npos) << r.err;
  const auto zero = sweep({"--isolate", "--child-timeout", "0"});
  EXPECT_EQ(zero.exit_code, 2) << zero.err;
  const auto help = sweep({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--isolate"), std::string::npos);
  EXPECT_NE(help.out.find("--child-timeout S"), std::string::npos);
}

}  // namespace
