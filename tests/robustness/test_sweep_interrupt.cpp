// SIGINT, SIGTERM, SIGHUP and SIGPIPE of `dualcap sweep`, with worker threads and with --isolate children: the
// sweep ends with 128 + the signal, every finished run stays in sweep.csv, TMPDIR (where the FMUs
// are unpacked) is empty again and no child process is left. A second signal ends a sweep whose
// run hangs; a SIGKILLed parent takes its children with it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/run_process.hpp"
#include "support/scratch_dir.hpp"

namespace testing_support = dualcap::master::testing;

namespace {

using namespace std::chrono_literals;
using testing_support::data_rows;
using testing_support::wait_for;

// The pids of the `dualcap sweep-child` processes that `parent` started (from /proc).
std::vector<int> children_of(int parent) {
  std::vector<int> pids;
  const std::string parent_text = std::to_string(parent);
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "cmdline", std::ios::binary);
    std::vector<std::string> words;
    for (std::string word; std::getline(in, word, '\0');) words.push_back(word);
    for (std::size_t i = 0; i + 2 < words.size(); ++i) {
      if (words[i] == "sweep-child" && words[i + 1] == "--parent-pid" && words[i + 2] == parent_text) pids.push_back(std::stoi(name));
    }
  }
  return pids;
}

class SweepInterrupt : public ::testing::TestWithParam<int> {
 protected:
  int start(std::vector<std::string> arguments) {
    arguments.insert(arguments.begin(), "sweep");
    arguments.insert(arguments.end(), {"--no-figures", "--progress", "none", "--out", out().string()});
    return testing_support::start_dualcap(arguments, tmp_.path(), capture_.path());
  }
  std::filesystem::path out() const { return work_.path() / "out"; }
  std::filesystem::path hang_grid() {
    const auto file = work_.path() / "hang.grid";
    testing_support::write_text(file, "contact.contact.friction = 0.668, 0.668, 0.1\n");  // CrashingContact hangs at 0.668
    return file;
  }

  testing_support::ScratchDir tmp_{"interrupt-tmp"};
  testing_support::ScratchDir capture_{"interrupt-capture"};
  testing_support::ScratchDir work_{"interrupt-work"};
};

std::string signal_name(const ::testing::TestParamInfo<int>& info) {
  switch (info.param) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "SIGPIPE";
  }
}

// Worker threads: the runs in flight finish, their engines (and unpacked FMUs) go.
TEST_P(SweepInterrupt, ThreadsStopInOrder) {
  const int pid = start({"--jobs", "2"});  // the paper's 660 runs through the FMUs
  ASSERT_TRUE(wait_for([&] { return data_rows(out() / "sweep.csv") >= 1; })) << "no run finished";
  ASSERT_EQ(kill(pid, GetParam()), 0);
  const auto r = testing_support::finish_dualcap(pid, capture_.path());
  EXPECT_EQ(r.exit_code, 128 + GetParam()) << r.err;
  EXPECT_NE(r.err.find("--resume finishes the sweep"), std::string::npos) << r.err;
  const std::size_t rows = data_rows(out() / "sweep.csv");
  EXPECT_GE(rows, 1u);
  EXPECT_LT(rows, 660u) << "the sweep ended before the signal";
  EXPECT_TRUE(tmp_.empty()) << tmp_.listing();
}

// --isolate: the parent kills its (here hanging) children, removes their TMPDIRs, records nothing for them.
TEST_P(SweepInterrupt, IsolatedChildrenAreKilledAndCleanedUp) {
  const int pid = start({"--isolate", "--jobs", "2", "--system", DUALCAP_CRASH_SYSTEM, "--grid", hang_grid().string()});
  ASSERT_TRUE(wait_for([&] { return children_of(pid).size() == 2; })) << "the children did not start";
  ASSERT_EQ(kill(pid, GetParam()), 0);
  const auto r = testing_support::finish_dualcap(pid, capture_.path());
  EXPECT_EQ(r.exit_code, 128 + GetParam()) << r.err;
  EXPECT_TRUE(children_of(pid).empty());
  EXPECT_EQ(data_rows(out() / "sweep.csv"), 0u);
  EXPECT_TRUE(tmp_.empty()) << tmp_.listing();
}

// A run that never returns: the first signal waits for it, the second ends the process at once,
// and TempDir's handler still removes the unpacked FMUs.
TEST_P(SweepInterrupt, ASecondSignalEndsAHangingThreadedSweep) {
  const int pid = start({"--jobs", "1", "--system", DUALCAP_CRASH_SYSTEM, "--grid", hang_grid().string()});
  ASSERT_TRUE(wait_for([&] { return !tmp_.empty(); })) << "no FMU unpacked";
  std::this_thread::sleep_for(300ms);  // into the hanging step
  ASSERT_EQ(kill(pid, GetParam()), 0);
  std::this_thread::sleep_for(300ms);
  int status = 0;
  EXPECT_EQ(waitpid(pid, &status, WNOHANG), 0) << "the first signal did not wait for the run in flight";
  ASSERT_EQ(kill(pid, GetParam()), 0);
  const auto r = testing_support::finish_dualcap(pid, capture_.path());
  EXPECT_EQ(r.exit_code, 128 + GetParam()) << r.err;
  EXPECT_TRUE(tmp_.empty()) << tmp_.listing();
}

// A closed terminal (SIGHUP) and kill -PIPE end a sweep in the same order.
INSTANTIATE_TEST_SUITE_P(Signals, SweepInterrupt, ::testing::Values(SIGINT, SIGTERM, SIGHUP, SIGPIPE), signal_name);

TEST(SweepInterruptKill, ChildrenDieWithASigkilledParent) {
  testing_support::ScratchDir tmp("kill-tmp"), capture("kill-capture"), work("kill-work");
  const auto grid = work.path() / "hang.grid";
  testing_support::write_text(grid, "contact.contact.friction = 0.668, 0.668\n");
  const int pid = testing_support::start_dualcap({"sweep", "--isolate", "--jobs", "2", "--system", DUALCAP_CRASH_SYSTEM, "--grid",
                                                  grid.string(), "--no-figures", "--progress", "none", "--out",
                                                  (work.path() / "out").string()},
                                                 tmp.path(), capture.path());
  ASSERT_TRUE(wait_for([&] { return children_of(pid).size() == 2; })) << "the children did not start";
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  (void)testing_support::finish_dualcap(pid, capture.path());
  // PR_SET_PDEATHSIG: the kernel kills them (SIGKILL leaves their TMPDIRs: nothing can remove them).
  EXPECT_TRUE(wait_for([&] { return children_of(pid).empty(); }, 10s)) << "orphaned sweep-child processes";
  std::filesystem::remove_all(tmp.path());
  std::filesystem::create_directories(tmp.path());
}

}  // namespace
