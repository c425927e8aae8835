// The figure scripts, dualcap's Python children: ended with `dualcap case` and `dualcap
// reproduce` when a signal ends those (none goes on drawing and writing afterwards); a closed
// reader of the output (`dualcap sweep | head -1`) gives no Python traceback and no failed
// command; and `reproduce` interrupted by SIGINT stops in order like `sweep`, keeps its finished
// runs and says how to continue (--resume), which then finishes the reproduction.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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

// A stand-in for a slow figure script: records its pid, then "draws" for 30 s and writes.
constexpr const char* kSlowScript =
    "import os, time\n"
    "with open(os.environ['DUALCAP_TEST_FIGURE_PIDS'], 'a') as f:\n"
    "    f.write(f'{os.getpid()}\\n')\n"
    "time.sleep(30)\n"
    "with open(os.environ['DUALCAP_TEST_FIGURE_PIDS'] + '.late', 'w') as f:\n"
    "    f.write('written after dualcap ended\\n')\n";

// Running, not a zombie left for its new parent to reap.
bool alive(int pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto end_of_name = line.rfind(')');
  return end_of_name != std::string::npos && end_of_name + 2 < line.size() && line[end_of_name + 2] != 'Z';
}

bool python_has_matplotlib() { return std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0; }

class FigureChildren : public ::testing::Test {
 protected:
  // The environment reaches dualcap and, through it, the scripts.
  void use_slow_scripts() {
    for (const char* name : {"case_figures.py", "outcome_maps.py"}) write_text(scripts_.path() / name, kSlowScript);
    ::setenv("DUALCAP_FIGURES_DIR", scripts_.path().c_str(), 1);
    ::setenv("DUALCAP_TEST_FIGURE_PIDS", pids_.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("DUALCAP_FIGURES_DIR");
    ::unsetenv("DUALCAP_TEST_FIGURE_PIDS");
  }
  // The pid of the first script started, once it has said it runs.
  int script_pid() {
    int pid = 0;
    EXPECT_TRUE(wait_for([&] {
      std::ifstream in(pids_);
      return static_cast<bool>(in >> pid);
    })) << "no figure script started";
    return pid;
  }
  // Signals `dualcap` (pid) while its script runs; the script must end with it.
  Result end_while_drawing(int pid, int signal_number) {
    const int script = script_pid();
    EXPECT_TRUE(alive(script));
    EXPECT_EQ(kill(pid, signal_number), 0);
    const Result r = finish(pid, capture_.path());
    EXPECT_TRUE(wait_for([&] { return !alive(script); }, std::chrono::seconds(10))) << "the figure script outlived dualcap";
    EXPECT_FALSE(std::filesystem::exists(pids_.string() + ".late"));
    EXPECT_TRUE(tmp_.empty()) << tmp_.listing();
    return r;
  }
  void write_grid(const std::string& name, const std::string& speed_ratios) {
    write_text(work_.path() / name, "controller.control.tracking_angle = 45:90:5\ncontroller.control.speed_ratio = " +
                                        speed_ratios + "\nV_h = 0.1, 0.25\n");
  }

  ScratchDir work_{"figures-work"};
  ScratchDir tmp_{"figures-tmp"};
  ScratchDir capture_{"figures-capture"};
  ScratchDir scripts_{"figures-scripts"};
  std::filesystem::path pids_ = capture_.path() / "figure-pids";
};

TEST_F(FigureChildren, SigtermToCaseEndsItsFigureScript) {
  use_slow_scripts();
  const int pid =
      start({"case", "3", "--set", "run.end_time=0.3", "--out", "case3"}, work_.path(), tmp_.path(), capture_.path());
  const Result r = end_while_drawing(pid, SIGTERM);
  EXPECT_EQ(r.exit_code, 128 + SIGTERM) << r.err;
}

TEST_F(FigureChildren, SigtermToReproduceEndsItsFigureScriptsAndSaysHowToContinue) {
  use_slow_scripts();
  // Two runs in-process: the figures begin within seconds also under the sanitizers.
  write_text(work_.path() / "two.grid",
             "controller.control.tracking_angle = 65, 80\ncontroller.control.speed_ratio = 5\nV_h = 0.25\n");
  const int pid = start({"reproduce", "--variants", "baseline", "--grid", "two.grid", "--engine", "direct", "--no-cases",
                         "--no-probability-maps", "--out", "repro", "--progress", "none"},
                        work_.path(), tmp_.path(), capture_.path());
  const Result r = end_while_drawing(pid, SIGTERM);
  EXPECT_EQ(r.exit_code, 128 + SIGTERM) << r.err;
  EXPECT_NE(r.err.find("dualcap reproduce: interrupted by signal 15"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("figure"), std::string::npos) << "an ended script is not a failure: " << r.err;
  EXPECT_FALSE(std::filesystem::exists(work_.path() / "repro/REPRODUCTION.md"));
}

TEST_F(FigureChildren, ReproduceInterruptedBySigintKeepsItsRunsAndResumeFinishes) {
  write_grid("grid", "1:21:4");  // 10 x 6 x 2 = 120 runs: seconds, signalled after the first
  const std::vector<std::string> command{"reproduce", "--variants", "baseline", "--grid", "grid", "--no-cases",
                                         "--no-probability-maps", "--no-figures", "--jobs", "2", "--out", "repro",
                                         "--progress", "none"};
  const auto table = work_.path() / "repro/table2/sweep.csv";
  const int pid = start(command, work_.path(), tmp_.path(), capture_.path());
  ASSERT_TRUE(wait_for([&] { return data_rows(table) >= 1; })) << "no run finished";
  ASSERT_EQ(kill(pid, SIGINT), 0);
  const Result r = finish(pid, capture_.path());
  EXPECT_EQ(r.exit_code, 128 + SIGINT) << r.err;
  EXPECT_NE(r.err.find("dualcap reproduce: interrupted by signal 2: the finished runs stay in repro; run the same command "
                       "with --resume to finish the rest\n"),
            std::string::npos)
      << r.err;
  const std::size_t kept = data_rows(table);
  EXPECT_GE(kept, 1u);
  EXPECT_LT(kept, 120u) << "the sweep was not stopped";
  std::string why;
  EXPECT_TRUE(whole_rows(read_text(table), why)) << why;
  EXPECT_TRUE(tmp_.empty()) << tmp_.listing();

  std::vector<std::string> resumed = command;
  resumed.emplace_back("--resume");
  const Result again = run_dualcap(resumed, work_.path(), tmp_.path(), capture_.path());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find(std::to_string(kept) + " already done"), std::string::npos) << again.out;
  EXPECT_EQ(data_rows(table), 120u);
  EXPECT_TRUE(std::filesystem::exists(work_.path() / "repro/REPRODUCTION.md"));
}

// `dualcap reproduce | head -1` with the reader gone before the first line: reproduce does not
// run the other sweeps for nobody, it stops in order as for SIGPIPE.
TEST_F(FigureChildren, AReproduceWhoseReaderWentAwayStopsInOrder) {
  write_grid("small.grid", "1, 5");
  int reader = -1;
  const int pid = start_with_pipe({"reproduce", "--variants", "table2,earlier", "--grid", "small.grid", "--no-cases",
                                   "--no-probability-maps", "--no-figures", "--out", "repro", "--progress", "none"},
                                  work_.path(), tmp_.path(), capture_.path(), reader);
  close(reader);
  const Result r = finish(pid, capture_.path());
  EXPECT_EQ(r.exit_code, 128 + SIGPIPE) << r.err;
  EXPECT_NE(r.err.find("dualcap reproduce: interrupted by signal 13"), std::string::npos) << r.err;
  EXPECT_EQ(data_rows(work_.path() / "repro/table2/sweep.csv"), 40u);
  EXPECT_FALSE(std::filesystem::exists(work_.path() / "repro/earlier")) << "the next sweep started";
  EXPECT_TRUE(tmp_.empty()) << tmp_.listing();
}

// `dualcap sweep ... | head -1`: the reader has its line and goes; the maps are still drawn, and
// the script's own line into the closed pipe is dropped quietly (dualcap itself, should it
// write after that, ends by SIGPIPE as usual).
TEST_F(FigureChildren, ASweepWhoseReaderWentAwayDrawsItsMapsWithoutATraceback) {
  if (!python_has_matplotlib()) GTEST_SKIP() << "no matplotlib in /usr/bin/python3";
  write_grid("small.grid", "1, 5");
  int reader = -1;
  const int pid =
      start_with_pipe({"sweep", "--grid", "small.grid", "--set", "run.end_time=0.3", "--out", "out", "--progress", "none"},
                      work_.path(), tmp_.path(), capture_.path(), reader);
  char c = 0;
  while (read(reader, &c, 1) == 1 && c != '\n') {
  }
  close(reader);  // head -1 has its line
  const Result r = finish(pid, capture_.path());
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 128 + SIGPIPE) << r.exit_code << "\n" << r.err;
  EXPECT_EQ(r.err.find("Traceback"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("figures failed"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(work_.path() / "out/outcome_maps.png")) << r.err;
  EXPECT_TRUE(tmp_.empty()) << tmp_.listing();
}

}  // namespace
}  // namespace dualcap::edges
