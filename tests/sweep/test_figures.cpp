// Figure scripts as child processes: started without waiting (reproduce draws while the next
// sweep runs), each outcome reported when waited for, and none left behind.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <string>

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

}  // namespace
}  // namespace dualcap::sweep
