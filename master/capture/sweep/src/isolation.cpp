#include "dualcap/sweep/isolation.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "dualcap/master/fmi/temp_dir.hpp"
#include "text.hpp"

extern char** environ;

namespace dualcap::sweep {
namespace {

using Clock = std::chrono::steady_clock;

// A row is one line; anything much longer than any real row is not one.
constexpr std::size_t kMaxRowBytes = 1 << 20;

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() { close(); }
  Fd(Fd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Fd& operator=(Fd&& other) noexcept {
    if (this != &other) {
      close();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  [[nodiscard]] int get() const noexcept { return fd_; }
  void close() noexcept {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
};

struct Pipe {
  Fd read, write;
};

// Close-on-exec, so that a sibling child spawned at the same time by another worker does not
// inherit this child's pipe ends (which would keep them open past this child's exit).
Pipe make_pipe() {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("isolated run: cannot make a pipe: ") + std::strerror(errno));
  return {Fd(fds[0]), Fd(fds[1])};
}

// posix_spawn's attribute and file-action objects, destroyed however we leave.
struct SpawnSetup {
  posix_spawnattr_t attr{};
  posix_spawn_file_actions_t actions{};
  SpawnSetup() {
    posix_spawnattr_init(&attr);
    posix_spawn_file_actions_init(&actions);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

// A spawned child that is killed and reaped if we leave before it has been (an exception).
class Child {
 public:
  explicit Child(pid_t pid) : pid_(pid) {}
  ~Child() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  [[nodiscard]] pid_t pid() const noexcept { return pid_; }
  void kill() const noexcept { ::kill(pid_, SIGKILL); }
  // True once the child has ended; it stays a zombie (WNOWAIT), so its pid cannot be reused
  // while a stop callback may still signal it.
  [[nodiscard]] bool ended() const noexcept {
    siginfo_t info{};
    return ::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid_;
  }
  int reap() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status;
  }

 private:
  pid_t pid_;
};

// The child's stderr, forwarded line by line with the run id in front; the last non-empty
// line is kept for the failure message.
class LogForwarder {
 public:
  explicit LogForwarder(std::size_t id) : prefix_("run " + std::to_string(id) + ": ") {}
  void add(std::string_view bytes) {
    for (char c : bytes) {
      if (c == '\n') {
        emit();
      } else if (pending_.size() < 4096) {
        pending_ += c;
      }
    }
  }
  void finish() {
    if (!pending_.empty()) emit();
  }
  [[nodiscard]] const std::string& last_line() const noexcept { return last_; }

 private:
  void emit() {
    std::string line = prefix_ + pending_ + '\n';
    std::fwrite(line.data(), 1, line.size(), stderr);  // one write: lines of workers do not mix
    if (!text::trim(pending_).empty()) last_ = std::string(text::trim(pending_));
    pending_.clear();
  }
  std::string prefix_;
  std::string pending_;
  std::string last_;
};

std::vector<std::string> child_environment(const std::filesystem::path& tmpdir) {
  std::vector<std::string> environment;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "TMPDIR=", 7) != 0) environment.emplace_back(*e);
  }
  environment.push_back("TMPDIR=" + tmpdir.string());
  return environment;
}

std::vector<char*> pointers(std::vector<std::string>& words) {
  std::vector<char*> out;
  for (std::string& w : words) out.push_back(w.data());
  out.push_back(nullptr);
  return out;
}

pid_t spawn_child(const IsolationSettings& settings, std::size_t id, const std::filesystem::path& tmpdir, int result_fd,
                  int log_fd) {
  std::vector<std::string> words = settings.child_command;
  words.push_back(std::to_string(id));
  std::vector<std::string> environment = child_environment(tmpdir);
  const std::vector<char*> argv = pointers(words);
  const std::vector<char*> envp = pointers(environment);

  SpawnSetup setup;
  posix_spawn_file_actions_addopen(&setup.actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&setup.actions, log_fd, 1);  // an FMU printing to stdout: a log line
  posix_spawn_file_actions_adddup2(&setup.actions, log_fd, 2);
  posix_spawn_file_actions_adddup2(&setup.actions, result_fd, kChildResultFd);
  // The parent blocks SIGINT/SIGTERM for its signal watcher: the child starts with them back to
  // normal. Its own process group: a terminal's Ctrl-C goes to the parent, which kills the child.
  sigset_t none;
  sigemptyset(&none);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (int sig : {SIGINT, SIGTERM, SIGPIPE, SIGHUP}) sigaddset(&defaults, sig);
  posix_spawnattr_setsigmask(&setup.attr, &none);
  posix_spawnattr_setsigdefault(&setup.attr, &defaults);
  posix_spawnattr_setpgroup(&setup.attr, 0);
  posix_spawnattr_setflags(&setup.attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, argv[0], &setup.actions, &setup.attr, argv.data(), envp.data());
  if (error != 0) throw std::runtime_error("isolated run: cannot start " + words.front() + ": " + std::strerror(error));
  return pid;
}

// The row the child wrote, if it is one row of this sweep for this id.
bool valid_row(const std::string& bytes, std::size_t id, std::size_t fields) {
  if (bytes.empty() || bytes.back() != '\n' || bytes.find('\n') != bytes.size() - 1) return false;
  const auto values = text::csv_fields(std::string_view(bytes).substr(0, bytes.size() - 1));
  return values.size() == fields && values.front() == std::to_string(id);
}

std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", s);
  return buffer;
}

}  // namespace

std::string describe_wait_status(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* abbreviation = sigabbrev_np(sig);
    return "killed by signal " + std::to_string(sig) + " (" + (abbreviation ? "SIG" + std::string(abbreviation) : "unknown") + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended with wait status " + std::to_string(status);
}

bool bind_child_to_parent(long parent) {
  // Dies with the parent, even when the parent is SIGKILLed. The check after it closes the race
  // of a parent that died before the call.
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) return false;
  return static_cast<long>(getppid()) == parent;
}

ChildOutcome run_in_child(const IsolationSettings& settings, std::size_t id, std::size_t fields, std::stop_token stop) {
  if (stop.stop_requested()) return {ChildOutcome::Kind::interrupted, {}};
  // The child's TMPDIR: what its FMUs unpack goes here and goes with it, however the child ends.
  const master::TempDir tmpdir("dualcap-run-");
  Pipe result = make_pipe();
  Pipe log = make_pipe();
  Child child(spawn_child(settings, id, tmpdir.path(), result.write.get(), log.write.get()));
  result.write.close();
  log.write.close();
  const auto start = Clock::now();
  const auto deadline = settings.timeout_seconds
                            ? start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*settings.timeout_seconds))
                            : Clock::time_point::max();
  const auto remaining_ms = [&]() -> int {
    if (deadline == Clock::time_point::max()) return 200;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    return static_cast<int>(std::clamp<long long>(left, 0, 200));
  };
  bool timed_out = false;
  const auto check_deadline = [&] {
    if (!timed_out && Clock::now() >= deadline) {
      timed_out = true;
      child.kill();
    }
  };

  std::string row;
  LogForwarder forwarder(id);
  {
    const std::stop_callback kill_on_stop(stop, [&child] { child.kill(); });
    std::array<pollfd, 2> fds{pollfd{result.read.get(), POLLIN, 0}, pollfd{log.read.get(), POLLIN, 0}};
    char buffer[4096];
    while (fds[0].fd >= 0 || fds[1].fd >= 0) {
      const int ready = ::poll(fds.data(), fds.size(), remaining_ms());
      if (ready < 0 && errno != EINTR) break;
      check_deadline();
      for (std::size_t k = 0; k < fds.size(); ++k) {
        if (fds[k].fd < 0 || (fds[k].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
        const ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          fds[k].fd = -1;  // end of file (the descriptor itself is closed by its Pipe)
          continue;
        }
        if (k == 0) {
          if (row.size() < kMaxRowBytes) row.append(buffer, static_cast<std::size_t>(n));
        } else {
          forwarder.add(std::string_view(buffer, static_cast<std::size_t>(n)));
        }
      }
    }
    forwarder.finish();
    // Both pipes are closed; a child that closed them itself may still run: wait, within the time.
    while (!child.ended()) {
      check_deadline();
      ::poll(nullptr, 0, 10);
    }
  }  // no stop callback runs after this: the pid may be reaped
  const int status = child.reap();

  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && valid_row(row, id, fields)) {
    return {ChildOutcome::Kind::row, std::move(row)};
  }
  if (stop.stop_requested()) return {ChildOutcome::Kind::interrupted, {}};
  const std::string last = forwarder.last_line().empty() ? std::string() : ": " + forwarder.last_line();
  if (timed_out) return {ChildOutcome::Kind::crashed, "child timed out after " + seconds_text(*settings.timeout_seconds) + " s (killed)"};
  if (WIFEXITED(status) && WEXITSTATUS(status) == kChildSetupFailure) return {ChildOutcome::Kind::setup_error, forwarder.last_line()};
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {ChildOutcome::Kind::crashed, "child gave no valid sweep.csv row" + last};
  return {ChildOutcome::Kind::crashed, "child " + describe_wait_status(status) + last};
}

}  // namespace dualcap::sweep
