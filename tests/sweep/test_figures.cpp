// Figure scripts as child processes: started without waiting (reproduce draws while the next
// sweep runs), each outcome reported when waited for, and none left behind.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "dualcap/sweep/figures.hpp"
#include "support.hpp"

namespace dualcap::sweep {
namespace {

using support::ScratchDir;
using support::write_text;

// Scripts in a scratch directory, found through DUALCAP_FIGURES_DIR (each test is a process of
// its own under CTest, so the variable is this test's).
class FigureScripts : public ::testing::Test {
 protected:
  void SetUp() override {
    if (access(python_interpreter().c_str(), X_OK) != 0) GTEST_SKIP() << "no " << python_interpreter();
    setenv("DUALCAP_FIGURES_DIR", dir_.path().c_str(), 1);
    // Waits (10 s at most) for the file its argument names: it succeeds only if the script
    // that writes that file runs while it waits.
    write_text(dir_ / "waits.py",
               "import os, sys, time\n"
               "for _ in range(1000):\n"
               "    if os.path.exists(sys.argv[1]): sys.exit(0)\n"
               "    time.sleep(0.01)\n"
               "sys.exit(1)\n");
    write_text(dir_ / "writes.py", "import sys\nopen(sys.argv[1], 'w').close()\n");
    write_text(dir_ / "fails.py", "raise SystemExit(2)\n");
    write_text(dir_ / "no_matplotlib.py", "raise SystemExit(3)\n");
  }
  void TearDown() override { unsetenv("DUALCAP_FIGURES_DIR"); }
  ScratchDir dir_{"figures"};
};

TEST_F(FigureScripts, AStartedScriptRunsBesideTheCallerUntilWaitedFor) {
  const std::array<std::string, 1> flag{(dir_ / "flag").string()};
  FigureProcess waiting = start_figure_script("waits.py", flag);
  FigureProcess writing = start_figure_script("writes.py", flag);
  EXPECT_EQ(writing.wait().status, FigureRun::Status::made);
  const FigureRun first = waiting.wait();
  EXPECT_EQ(first.status, FigureRun::Status::made) << first.message;
  EXPECT_EQ(waiting.wait().status, FigureRun::Status::made);  // asked again: the same answer
}

TEST_F(FigureScripts, EachOutcomeIsReportedWhenWaitedFor) {
  const FigureRun failed = start_figure_script("fails.py", {}).wait();
  EXPECT_EQ(failed.status, FigureRun::Status::failed);
  EXPECT_EQ(failed.message, "figures failed: fails.py exited with status 2");
  const FigureRun skipped = run_figure_script("no_matplotlib.py", {});
  EXPECT_EQ(skipped.status, FigureRun::Status::skipped);
  EXPECT_NE(skipped.message.find("python3-matplotlib"), std::string::npos) << skipped.message;
  const FigureRun missing = start_figure_script("absent.py", {}).wait();
  EXPECT_EQ(missing.status, FigureRun::Status::skipped);
  EXPECT_NE(missing.message.find("absent.py not found"), std::string::npos) << missing.message;
}

TEST_F(FigureScripts, AScriptNobodyWaitsForIsReapedWithItsHandle) {
  {
    const std::array<std::string, 1> flag{(dir_ / "flag").string()};
    FigureProcess moved_from = start_figure_script("writes.py", flag);
    FigureProcess held = std::move(moved_from);
  }
  // This test's process has no other children: none is left, not even a zombie.
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

// FigureServer: many jobs, one interpreter. DUALCAP_PYTHON is a wrapper that counts its starts.
class FigureServerJobs : public FigureScripts {
 protected:
  void SetUp() override {
    FigureScripts::SetUp();
    if (IsSkipped()) return;
    write_text(dir_ / "python",
               "#!/bin/sh\necho started >> '" + (dir_ / "starts").string() + "'\nexec /usr/bin/python3 \"$@\"\n");
    std::filesystem::permissions(dir_ / "python", std::filesystem::perms::owner_all);
    setenv("DUALCAP_PYTHON", (dir_ / "python").c_str(), 1);
    // A script of the real kind: main(argv) returns the status, the top level only defines.
    write_text(dir_ / "counts.py",
               "import sys\n"
               "def main(argv):\n"
               "    with open(argv[0], 'a') as f: f.write('job\\n')\n"
               "    return 0\n"
               "if __name__ == '__main__':\n"
               "    sys.exit(main(sys.argv[1:]))\n");
    write_text(dir_ / "raises.py", "def main(argv):\n    raise RuntimeError('drawing failed')\n");
  }
  void TearDown() override {
    unsetenv("DUALCAP_PYTHON");
    FigureScripts::TearDown();
  }
  std::size_t starts() {
    return std::filesystem::exists(dir_ / "starts") ? support::lines_of(support::read_text(dir_ / "starts")).size() : 0;
  }
};

TEST_F(FigureServerJobs, ManyJobsStartPythonOnceAndAFailedJobDoesNotStopTheNext) {
  const std::array<std::string, 1> jobs_file{(dir_ / "jobs").string()};
  const std::array<std::string, 1> flag{(dir_ / "flag").string()};
  {
    FigureServer server;
    server.submit("counts.py", jobs_file);
    server.submit("fails.py", {});
    server.submit("raises.py", {});
    server.submit("writes.py", flag);
    server.submit("absent.py", {});
    server.submit("no_matplotlib.py", {});
    server.submit("counts.py", jobs_file);
    EXPECT_EQ(server.pending(), 7u);
    EXPECT_EQ(server.wait_oldest().status, FigureRun::Status::made);
    const FigureRun failed = server.wait_oldest();
    EXPECT_EQ(failed.status, FigureRun::Status::failed);
    EXPECT_EQ(failed.message, "figures failed: fails.py exited with status 2");
    EXPECT_EQ(server.wait_oldest().message, "figures failed: raises.py exited with status 1");
    EXPECT_EQ(server.wait_oldest().status, FigureRun::Status::made);
    EXPECT_TRUE(std::filesystem::exists(dir_ / "flag"));
    const FigureRun missing = server.wait_oldest();
    EXPECT_EQ(missing.status, FigureRun::Status::skipped);
    EXPECT_NE(missing.message.find("absent.py not found"), std::string::npos) << missing.message;
    const FigureRun skipped = server.wait_oldest();
    EXPECT_EQ(skipped.status, FigureRun::Status::skipped);
    EXPECT_NE(skipped.message.find("python3-matplotlib"), std::string::npos) << skipped.message;
    EXPECT_EQ(server.wait_oldest().status, FigureRun::Status::made);
    EXPECT_EQ(server.pending(), 0u);
  }
  EXPECT_EQ(starts(), 1u);
  EXPECT_EQ(support::lines_of(support::read_text(dir_ / "jobs")).size(), 2u);
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1) << "the server was not reaped";
}

// What a job changes in matplotlib does not reach the next one: its open figures are closed and
// its rcParams put back.
TEST_F(FigureServerJobs, MatplotlibStateDoesNotLeakBetweenJobs) {
  if (!support::python_has_matplotlib()) GTEST_SKIP() << "no matplotlib in /usr/bin/python3";
  write_text(dir_ / "changes.py",
             "import matplotlib\nmatplotlib.use('Agg')\nimport matplotlib.pyplot as plt\n"
             "def main(argv):\n"
             "    matplotlib.rcParams['lines.linewidth'] = 9.0\n"
             "    plt.figure()\n"
             "    return 0\n");
  write_text(dir_ / "checks.py",
             "import matplotlib\nimport matplotlib.pyplot as plt\n"
             "def main(argv):\n"
             "    return 0 if matplotlib.rcParams['lines.linewidth'] == 1.5 and not plt.get_fignums() else 1\n");
  FigureServer server;
  server.submit("changes.py", {});
  server.submit("checks.py", {});
  EXPECT_EQ(server.wait_oldest().status, FigureRun::Status::made);
  const FigureRun checked = server.wait_oldest();
  EXPECT_EQ(checked.status, FigureRun::Status::made) << checked.message;
}

// A server ended under its jobs (terminate_all, as reproduce does on a signal) fails the job it
// was drawing and those after it; the next job starts another server.
TEST_F(FigureServerJobs, AnEndedServerFailsItsJobsAndTheNextJobStartsAnother) {
  write_text(dir_ / "sleeps.py", "import time\ndef main(argv):\n    time.sleep(30)\n");
  const std::array<std::string, 1> flag{(dir_ / "flag").string()};
  FigureServer server;
  server.submit("sleeps.py", {});
  server.submit("writes.py", flag);
  for (int waited = 0; waited < 1000 && starts() == 0; ++waited) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(starts(), 1u);
  master::SignalTerminatedChild::terminate_all();
  const FigureRun ended = server.wait_oldest();
  EXPECT_EQ(ended.status, FigureRun::Status::failed);
  EXPECT_EQ(ended.message, "figures failed: the figure server was ended by signal 15 while drawing sleeps.py") << ended.message;
  EXPECT_EQ(server.wait_oldest().message, "figures failed: the figure server was ended by signal 15 before drawing writes.py");
  server.submit("writes.py", flag);
  EXPECT_EQ(server.wait_oldest().status, FigureRun::Status::made);
  EXPECT_EQ(starts(), 2u);
}

}  // namespace
}  // namespace dualcap::sweep
