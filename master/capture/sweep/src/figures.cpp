#include "dualcap/sweep/figures.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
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

// What an exit status of a figure script means (128 + N: ended by signal N).
FigureRun outcome_of(const std::string& script, int exit_status) {
  if (exit_status == 0) return {FigureRun::Status::made, {}};
  if (exit_status == 3) {
    return {FigureRun::Status::skipped,
            "figures skipped: " + python_interpreter() + " has no matplotlib (install the Debian package python3-matplotlib)"};
  }
  return {FigureRun::Status::failed, "figures failed: " + script + " exited with status " + std::to_string(exit_status)};
}

int exit_status_of(int wait_status) {
  return WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
}

// posix_spawn of `words` (words[0] the interpreter), with `actions` (nullptr: none); 0 or the
// error. A command that takes its signals on a watcher thread (InterruptWatcher) blocks them:
// the child starts with none blocked, so that SIGTERM (ours, or a user's) ends it. What we
// ignore it still ignores.
int spawn_python(std::vector<std::string> words, const posix_spawn_file_actions_t* actions, pid_t& pid) {
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  const int error = posix_spawn(&pid, argv[0], actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  return error;
}

// A JSON string literal of `text`; bytes that are not ASCII pass as they are (the server reads
// them back with surrogateescape, so a path need not be UTF-8).
std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      std::array<char, 8> escaped{};
      std::snprintf(escaped.data(), escaped.size(), "\\u%04x", static_cast<unsigned>(c));
      out += escaped.data();
    } else {
      out += c;
    }
  }
  return out + '"';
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
  result_ = outcome_of(script_, exit_status_of(status));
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
  pid_t pid = 0;
  if (const int error = spawn_python(std::move(words), nullptr, pid); error != 0) {
    return FigureProcess({FigureRun::Status::skipped, "figures skipped: cannot start " + python + ": " + std::strerror(error)});
  }
  return FigureProcess(pid, script);
}

// The descriptor the server's end of the socket has in the server (its --channel).
constexpr int kServerChannel = 3;

FigureServer::~FigureServer() { (void)stop(); }

std::optional<FigureRun> FigureServer::start() {
  const std::string python = python_interpreter();
  if (access(python.c_str(), X_OK) != 0) {
    return FigureRun{FigureRun::Status::skipped, "figures skipped: no Python interpreter at " + python +
                                                     " (install python3 and python3-matplotlib, or set DUALCAP_PYTHON)"};
  }
  std::filesystem::path server = figures_directory() / "figure_server.py";
  if (!std::filesystem::exists(server)) server = std::filesystem::path(DUALCAP_FIGURES_SOURCE_DIR) / "figure_server.py";
  if (!std::filesystem::exists(server)) {
    return FigureRun{FigureRun::Status::skipped,
                     "figures skipped: " + server.string() + " not found (set DUALCAP_FIGURES_DIR)"};
  }
  // A socket, not pipes: its writes take MSG_NOSIGNAL, so that a server that has died is an
  // error here (EPIPE) and not a SIGPIPE, which reproduce's signal watcher takes as a stop.
  // Both ends close on exec, so that no other child (an isolated run) holds the server's input
  // open; the server's end becomes its descriptor 3 (dup2 clears the flag there).
  std::array<int, 2> ends{-1, -1};
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends.data()) != 0) {
    return FigureRun{FigureRun::Status::failed, std::string("figures failed: no socket for the figure server: ") +
                                                    std::strerror(errno)};
  }
  int error = 0;
  if (ends[1] == kServerChannel) {  // dup2 onto itself would leave close-on-exec set
    const int moved = fcntl(ends[1], F_DUPFD_CLOEXEC, kServerChannel + 1);
    error = moved < 0 ? errno : 0;
    close(ends[1]);
    ends[1] = moved;
  }
  pid_t pid = 0;
  if (error == 0) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, ends[1], kServerChannel);
    error = spawn_python({python, server.string(), "--channel", std::to_string(kServerChannel)}, &actions, pid);
    posix_spawn_file_actions_destroy(&actions);
    close(ends[1]);
  }
  if (error != 0) {
    close(ends[0]);
    return FigureRun{FigureRun::Status::skipped, "figures skipped: cannot start " + python + ": " + std::strerror(error)};
  }
  pid_ = pid;
  channel_ = ends[0];
  received_.clear();
  on_signal_ = std::make_unique<master::SignalTerminatedChild>(pid);
  return std::nullopt;
}

int FigureServer::stop() noexcept {
  if (channel_ >= 0) close(std::exchange(channel_, -1));
  if (pid_ < 0) return -1;
  int status = 0;
  if (!wait_for_exit(std::exchange(pid_, -1), on_signal_, status)) return -1;
  return exit_status_of(status);
}

void FigureServer::abandon(int exit_status, Job* running) {
  const std::string how = exit_status < 0   ? "ended"
                          : exit_status > 128 ? "was ended by signal " + std::to_string(exit_status - 128)
                                              : "exited with status " + std::to_string(exit_status);
  const auto fail = [&](Job& job, const char* when) {
    if (!job.decided) {
      job.decided = FigureRun{FigureRun::Status::failed, "figures failed: the figure server " + how + when + job.script};
    }
  };
  if (running != nullptr) fail(*running, " while drawing ");
  for (Job& job : jobs_) fail(job, " before drawing ");
}

void FigureServer::submit(const std::string& script, std::span<const std::string> arguments) {
  const std::filesystem::path path = figures_directory() / script;
  Job job{script, std::nullopt};
  if (pid_ < 0) job.decided = start();
  if (!job.decided && !std::filesystem::exists(path)) {
    job.decided = FigureRun{FigureRun::Status::skipped,
                            "figures skipped: " + path.string() + " not found (set DUALCAP_FIGURES_DIR)"};
  }
  if (!job.decided) {
    std::string line = "{\"script\": " + json_string(path.string()) + ", \"args\": [";
    for (std::size_t i = 0; i < arguments.size(); ++i) line += (i == 0 ? "" : ", ") + json_string(arguments[i]);
    line += "]}\n";
    for (std::size_t sent = 0; sent < line.size();) {
      const ssize_t n = send(channel_, line.data() + sent, line.size() - sent, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        jobs_.push_back(std::move(job));
        abandon(stop(), nullptr);
        return;
      }
      sent += static_cast<std::size_t>(n);
    }
  }
  jobs_.push_back(std::move(job));
}

bool FigureServer::read_answer(int& status) {
  while (channel_ >= 0) {
    if (const auto end = received_.find('\n'); end != std::string::npos) {
      const auto [rest, error] = std::from_chars(received_.data(), received_.data() + end, status);
      const bool whole = error == std::errc() && rest == received_.data() + end;
      received_.erase(0, end + 1);
      return whole;
    }
    std::array<char, 256> buffer{};
    const ssize_t n = read(channel_, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    received_.append(buffer.data(), static_cast<std::size_t>(n));
  }
  return false;
}

FigureRun FigureServer::wait_oldest() {
  if (jobs_.empty()) return {FigureRun::Status::failed, "figures failed: no figure job to wait for"};
  Job job = std::move(jobs_.front());
  jobs_.pop_front();
  if (job.decided) return *job.decided;
  int status = 0;
  if (read_answer(status)) return outcome_of(job.script, status);
  // No answer: the server was ended (terminate_all, a signal) or died; the jobs it still had
  // fail with it, and the next submit starts another.
  abandon(stop(), &job);
  return *job.decided;
}

}  // namespace dualcap::sweep
