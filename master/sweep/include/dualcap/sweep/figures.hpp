// The figure scripts (master/figures/*.py, matplotlib) run after a case or a sweep. The
// interpreter is $DUALCAP_PYTHON, else /usr/bin/python3 (Debian's, with python3-matplotlib: the
// PATH python3 may be another one); the scripts are found in $DUALCAP_FIGURES_DIR, else in the
// source tree this binary was built from.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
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

// start_figure_script, then wait.
[[nodiscard]] FigureRun run_figure_script(const std::string& script, std::span<const std::string> arguments);

}  // namespace dualcap::sweep
