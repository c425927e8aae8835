#include "dualcap/sweep/figures.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

extern char** environ;

namespace dualcap::sweep {

std::filesystem::path figures_directory() {
  if (const char* dir = std::getenv("DUALCAP_FIGURES_DIR"); dir != nullptr && *dir != '\0') return dir;
  return DUALCAP_FIGURES_SOURCE_DIR;
}

std::string python_interpreter() {
  if (const char* python = std::getenv("DUALCAP_PYTHON"); python != nullptr && *python != '\0') return python;
  return "/usr/bin/python3";
}

FigureProcess::FigureProcess(pid_t pid, std::string script)
    : pid_(pid), script_(std::move(script)), on_signal_(std::make_unique<master::SignalTerminatedChild>(pid)) {}

FigureProcess::FigureProcess(FigureProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)),
      script_(std::move(other.script_)),
      result_(std::move(other.result_)),
      on_signal_(std::move(other.on_signal_)) {}

FigureProcess& FigureProcess::operator=(FigureProcess&& other) noexcept {
  if (this != &other) {
    reap();
    pid_ = std::exchange(other.pid_, -1);
    script_ = std::move(other.script_);
    result_ = std::move(other.result_);
    on_signal_ = std::move(other.on_signal_);
  }
  return *this;
}

FigureProcess::~FigureProcess() { reap(); }

namespace {

// Waits through interruptions until the child has ended, then unregisters it from the signal
// handler (`on_signal`) before reaping it: the pid stays the zombie's until then, so a signal
// can never make the handler kill another process that got the pid. False (errno set) when the
// child cannot be waited for.
bool wait_for_exit(pid_t pid, std::unique_ptr<master::SignalTerminatedChild>& on_signal, int& status) noexcept {
  siginfo_t info{};
  while (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT) < 0) {
    if (errno != EINTR) return false;
  }
  on_signal.reset();
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  return true;
}

}  // namespace

// A script nobody asked about any more (an error ended the run): no zombie, and no message to build.
void FigureProcess::reap() noexcept {
  if (pid_ < 0) return;
  int status = 0;
  (void)wait_for_exit(std::exchange(pid_, -1), on_signal_, status);
}

FigureRun FigureProcess::wait() {
  if (pid_ < 0) return result_;
  int status = 0;
  if (!wait_for_exit(std::exchange(pid_, -1), on_signal_, status)) {
    result_ = {FigureRun::Status::failed, "figures: waiting for " + script_ + " failed: " + std::strerror(errno)};
    return result_;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    result_ = {FigureRun::Status::made, {}};
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 3) {
    result_ = {FigureRun::Status::skipped,
               "figures skipped: " + python_interpreter() + " has no matplotlib (install the Debian package python3-matplotlib)"};
  } else {
    result_ = {FigureRun::Status::failed, "figures failed: " + script_ + " exited with status " +
                                              std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status))};
  }
  return result_;
}

FigureRun run_figure_script(const std::string& script, std::span<const std::string> arguments) {
  return start_figure_script(script, arguments).wait();
}

FigureProcess start_figure_script(const std::string& script, std::span<const std::string> arguments) {
  const std::string python = python_interpreter();
  const std::filesystem::path path = figures_directory() / script;
  if (access(python.c_str(), X_OK) != 0) {
    return FigureProcess({FigureRun::Status::skipped, "figures skipped: no Python interpreter at " + python +
                                                          " (install python3 and python3-matplotlib, or set DUALCAP_PYTHON)"});
  }
  if (!std::filesystem::exists(path)) {
    return FigureProcess(
        {FigureRun::Status::skipped, "figures skipped: " + path.string() + " not found (set DUALCAP_FIGURES_DIR)"});
  }
  std::vector<std::string> words{python, path.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  // A command that takes its signals on a watcher thread (InterruptWatcher) blocks them: the
  // script starts with none blocked, so that SIGTERM (ours, or a user's) ends it. What we
  // ignore it still ignores.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, python.c_str(), nullptr, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) {
    return FigureProcess({FigureRun::Status::skipped, "figures skipped: cannot start " + python + ": " + std::strerror(error)});
  }
  return FigureProcess(pid, script);
}

}  // namespace dualcap::sweep
