// The figure scripts (master/capture/figures/*.py, matplotlib) run after a case or a sweep. The
// interpreter is $DUALCAP_PYTHON, else /usr/bin/python3 (Debian's, with python3-matplotlib: the
// PATH python3 may be another one); the scripts are found in $DUALCAP_FIGURES_DIR, else in the
// source tree this binary was built from.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "dualcap/master/io/signal_cleanup.hpp"

namespace dualcap::sweep {

struct FigureRun {
  enum class Status {
    made,
    skipped,  // no interpreter, no matplotlib, no script: the CSV/JSON outputs stand alone
    failed,   // the script ran and failed
  };
  Status status = Status::made;
  std::string message;  // why not, in words (to print), or empty
  [[nodiscard]] bool made() const noexcept { return status == Status::made; }
};

[[nodiscard]] std::filesystem::path figures_directory();
[[nodiscard]] std::string python_interpreter();

// A figure script started and not yet waited for, so that the caller can go on (reproduce runs
// the next sweep while matplotlib draws the last one). Destroying it waits for the script.
// While it runs, a signal, crash or FMU exit() that ends dualcap sends it SIGTERM
// (master::SignalTerminatedChild), so that no script goes on writing after dualcap has ended.
class FigureProcess {
 public:
  explicit FigureProcess(FigureRun not_started) : result_(std::move(not_started)) {}
  FigureProcess(FigureProcess&& other) noexcept;
  FigureProcess& operator=(FigureProcess&& other) noexcept;
  FigureProcess(const FigureProcess&) = delete;
  FigureProcess& operator=(const FigureProcess&) = delete;
  ~FigureProcess();

  // The script's outcome; waits for it the first time, returns the same afterwards.
  [[nodiscard]] FigureRun wait();

 private:
  // Only start_figure_script starts a child, and so owns a pid to hand over.
  friend FigureProcess start_figure_script(const std::string& script, std::span<const std::string> arguments);
  FigureProcess(pid_t pid, std::string script);
  void reap() noexcept;
  pid_t pid_ = -1;  // -1: not running (never started, or waited for)
  std::string script_;
  FigureRun result_;
  std::unique_ptr<master::SignalTerminatedChild> on_signal_;  // registered while pid_ runs
};

// Starts `python SCRIPT ARGS...` (no shell). A missing interpreter or script, or a script that
// exits 3 (matplotlib missing: the scripts check), is `skipped`; any other exit status is
// `failed`; the script's own output goes to this process's stdout/stderr.
[[nodiscard]] FigureProcess start_figure_script(const std::string& script, std::span<const std::string> arguments);

// Many figure jobs drawn by one Python process (figure_server.py) one after the other, in the
// order they are given: the interpreter starts and matplotlib is imported once, not once a job.
// submit() hands a job over and returns at once (reproduce runs the next sweep meanwhile);
// wait_oldest() waits for the oldest job not yet waited for and gives its outcome as
// start_figure_script would have (made, skipped with the same messages, failed with the script's
// exit status). The process starts with the first job and, like a FigureProcess, is sent SIGTERM
// (master::SignalTerminatedChild) when dualcap ends by a signal; SignalTerminatedChild::
// terminate_all() ends it too, and then every job still waited for fails. Destroying the server
// lets it finish the jobs it has and waits for it. The server is figure_server.py from
// $DUALCAP_FIGURES_DIR if that holds one, else the one in the source tree, so that a directory
// of replacement scripts need not carry it.
class FigureServer {
 public:
  FigureServer() = default;
  FigureServer(const FigureServer&) = delete;
  FigureServer& operator=(const FigureServer&) = delete;
  ~FigureServer();

  void submit(const std::string& script, std::span<const std::string> arguments);
  // Jobs submitted and not yet waited for.
  [[nodiscard]] std::size_t pending() const noexcept { return jobs_.size(); }
  // The oldest pending job's outcome; a job that cannot be waited for (none pending) is failed.
  [[nodiscard]] FigureRun wait_oldest();

 private:
  struct Job {
    std::string script;
    std::optional<FigureRun> decided;  // known without the server: no interpreter, no script, ...
  };
  [[nodiscard]] std::optional<FigureRun> start();
  // Closes the channel and reaps the process (the server ends at the end of its input, after
  // the jobs it has); its exit status (128 + N: signal N), -1 when none ran or it cannot be known.
  int stop() noexcept;
  // Fails `running` and every pending job not yet decided: the server ended without answering.
  void abandon(int exit_status, Job* running);
  [[nodiscard]] bool read_answer(int& status);
  pid_t pid_ = -1;
  int channel_ = -1;     // our end of the socket the jobs and their answers go through
  std::string received_;  // what the server has answered beyond the answers read
  std::deque<Job> jobs_;
  std::unique_ptr<master::SignalTerminatedChild> on_signal_;  // registered while pid_ runs
};

// start_figure_script, then wait.
[[nodiscard]] FigureRun run_figure_script(const std::string& script, std::span<const std::string> arguments);

}  // namespace dualcap::sweep
