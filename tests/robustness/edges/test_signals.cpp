// A run ended by SIGHUP (a closed terminal), SIGPIPE (a closed reader of
// its output) or SIGQUIT (Ctrl-\) leaves no temporary folder (dualcap-fmu-*, dualcap-ssp-*)
// in its TMPDIR and no half row in any CSV, like SIGINT and SIGTERM; with SIGPIPE ignored, the
// failed write to standard output ends the run the same way, with a message. (Threaded and
// --isolate sweeps under all four signals: ../test_sweep_interrupt.cpp.)
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "edge_support.hpp"
#include "support/run_process.hpp"  // wait_for
#include "support/scratch_dir.hpp"

namespace dualcap::edges {
namespace {

using master::testing::data_rows;
using master::testing::read_text;
using master::testing::ScratchDir;
using master::testing::wait_for;
using master::testing::write_text;

// Reads from `fd` until `lines` line breaks came (or the writer ended).
void read_lines(int fd, int lines) {
  char buffer[4096];
  int seen = 0;
  while (seen < lines) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n <= 0) return;
    for (ssize_t i = 0; i < n; ++i) seen += buffer[i] == '\n';
  }
}

class Signals : public ::testing::Test {
 protected:
  void expect_clean(const Result& r) {
    EXPECT_TRUE(tmp_.empty()) << "left in TMPDIR:\n" << tmp_.listing() << r.err;
    EXPECT_TRUE(leftovers(work_.path()).empty()) << leftovers(work_.path()).front();
  }
  void expect_whole_rows(const std::filesystem::path& csv) {
    if (!std::filesystem::exists(csv)) return;
    std::string why;
    EXPECT_TRUE(whole_rows(read_text(csv), why)) << csv << ": " << why;
  }
  // `simulate capture.ssp` for 30 s: long enough to be signalled well inside its loop.
  std::vector<std::string> long_system_run() { return {"simulate", DUALCAP_CAPTURE_SSP, "--stop", "30"}; }

  // A run writing --output keep.csv (as a temporary beside it) gets `signal_number`.
  void signal_a_run_writing_a_file(int signal_number) {
    const auto work = work_.path();
    write_text(work / "keep.csv", "precious\n");
    const int pid = start({"simulate", DUALCAP_CAPTURE_SSP, "--stop", "30", "--output", "keep.csv"}, work, tmp_.path(),
                          capture_.path());
    ASSERT_TRUE(wait_for([&] {
      for (const auto& e : std::filesystem::directory_iterator(work)) {
        if (e.path().filename().string().starts_with(".keep.csv.part") && std::filesystem::file_size(e.path()) > 0) return true;
      }
      return false;
    })) << "the run did not start writing";
    ASSERT_EQ(kill(pid, signal_number), 0);
    const Result r = finish(pid, capture_.path());
    EXPECT_EQ(r.exit_code, 128 + signal_number) << r.err;
    EXPECT_EQ(read_text(work / "keep.csv"), "precious\n");  // never half a result
    expect_clean(r);
  }

  ScratchDir work_{"signal-work"};
  ScratchDir tmp_{"signal-tmp"};
  ScratchDir capture_{"signal-capture"};
};

// The example: `dualcap simulate build/capture.ssp --stop 2 | head -2` left 3
// dualcap-fmu-* and 1 dualcap-ssp-* folders.
TEST_F(Signals, SimulateWithAClosedReaderEndsBySigpipeAndCleansUp) {
  int reader = -1;
  const int pid = start_with_pipe(long_system_run(), work_.path(), tmp_.path(), capture_.path(), reader);
  read_lines(reader, 2);
  close(reader);  // head -2 has what it wanted
  const Result r = finish(pid, capture_.path());
  EXPECT_EQ(r.exit_code, 128 + SIGPIPE) << r.err;
  expect_clean(r);
}

TEST_F(Signals, WithSigpipeIgnoredTheFailedWriteEndsTheRunWithAMessage) {
  int reader = -1;
  const int pid = start_with_pipe(long_system_run(), work_.path(), tmp_.path(), capture_.path(), reader, true);
  read_lines(reader, 2);
  close(reader);
  const Result r = finish(pid, capture_.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write standard output"), std::string::npos) << r.err;
  expect_clean(r);
}

TEST_F(Signals, SimulateEndedBySighupLeavesNoTemporaryAndTheOldResult) { signal_a_run_writing_a_file(SIGHUP); }
// SIGQUIT (Ctrl-\) keeps its default afterwards, a core dump: none here, the limit is 0.
TEST_F(Signals, SimulateEndedBySigquitLeavesNoTemporaryAndTheOldResult) {
  const rlimit no_core{0, 0};
  ASSERT_EQ(setrlimit(RLIMIT_CORE, &no_core), 0);
  signal_a_run_writing_a_file(SIGQUIT);
}
TEST_F(Signals, SimulateEndedBySigpipeLeavesNoTemporaryAndTheOldResult) { signal_a_run_writing_a_file(SIGPIPE); }

// `dualcap sweep --jobs 2` whose reader went away: the runs finish, every row is whole, the
// unpacked FMUs are gone, and the summary that nobody reads ends the command by SIGPIPE.
TEST_F(Signals, SweepWithAClosedReaderKeepsWholeRowsAndCleansUp) {
  write_text(work_.path() / "small.grid",
             "controller.control.tracking_angle = 65, 80\ncontroller.control.speed_ratio = 1:7:6\nV_h = 0.1, 0.25\n");
  int reader = -1;
  const int pid = start_with_pipe({"sweep", "--jobs", "2", "--grid", "small.grid", "--set", "run.end_time=0.3", "--out", "out",
                                   "--no-figures", "--progress", "lines"},
                                  work_.path(), tmp_.path(), capture_.path(), reader);
  close(reader);
  const Result r = finish(pid, capture_.path());
  EXPECT_EQ(r.exit_code, 128 + SIGPIPE) << r.err;
  EXPECT_EQ(data_rows(work_.path() / "out/sweep.csv"), 8u) << r.err;
  expect_whole_rows(work_.path() / "out/sweep.csv");
  expect_clean(r);
}

// SIGHUP and SIGPIPE in the middle of the paper's sweep through the FMUs.
class SweepSignals : public Signals, public ::testing::WithParamInterface<int> {};

TEST_P(SweepSignals, EndTheSweepInOrderWithWholeRows) {
  const int pid = start({"sweep", "--jobs", "2", "--out", "out", "--no-figures", "--progress", "none"}, work_.path(), tmp_.path(),
                        capture_.path());
  ASSERT_TRUE(wait_for([&] { return data_rows(work_.path() / "out/sweep.csv") >= 1; })) << "no run finished";
  ASSERT_EQ(kill(pid, GetParam()), 0);
  const Result r = finish(pid, capture_.path());
  EXPECT_EQ(r.exit_code, 128 + GetParam()) << r.err;
  EXPECT_NE(r.err.find("--resume finishes the sweep"), std::string::npos) << r.err;
  expect_whole_rows(work_.path() / "out/sweep.csv");
  expect_clean(r);
}

INSTANTIATE_TEST_SUITE_P(HupAndPipe, SweepSignals, ::testing::Values(SIGHUP, SIGPIPE),
                         [](const ::testing::TestParamInfo<int>& info) { return info.param == SIGHUP ? "SIGHUP" : "SIGPIPE"; });

}  // namespace
}  // namespace dualcap::edges
