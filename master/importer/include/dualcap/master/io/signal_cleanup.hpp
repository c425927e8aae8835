// Paths removed when the process is ended by SIGINT, SIGTERM, SIGHUP, SIGPIPE or SIGQUIT, by a
// fatal signal (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) or by an FMU that calls exit() or
// quick_exit() inside an FMI call: the unpacked FMUs (TempDir) and the not yet committed result
// files (AtomicFile). RAII cannot run when the process ends that way, so every such path is also
// registered here while it lives; so are child processes to end with it (SignalTerminatedChild:
// the figure scripts), which are sent SIGTERM.
//
// The registry is a small fixed table of lock-free slots: process-wide mutable state, allowed
// here (with the FMI call in progress of fmi/call_in_progress.hpp and the crash advice below)
// because a signal handler can reach nothing else. Handlers installed on the first registration
// (or install()) remove every registered tree using only async-signal-safe calls (openat,
// getdents64, unlinkat, close, kill). For the five ending signals they then restore the previous
// disposition of the signal and re-raise it, so the process still ends the way it would have
// without us (exit 128 + the signal, a core dump for SIGQUIT, or the application's own handler).
// For the fatal signals they first write one line to stderr (write(2)) naming the FMU, its
// instance and the FMI call that was running in the faulting thread (or saying that none was),
// then let the signal end the process as before (139 for SIGSEGV, 134 for SIGABRT). An exit()
// inside an FMI call (seen by an on_exit handler, which alone learns the status; at_quick_exit
// for quick_exit()) is reported the same way and ends the process with _exit(1); an exit outside
// any FMI call is left alone. An FMU calling _exit() is not seen. Limits, by design:
//  - at most kMaxRegistered paths are covered at once (more are still removed by RAII);
//  - removal descends kMaxSignalDepth levels; paths of kMaxPathLength bytes or more are not
//    registered;
//  - other threads keep running while the handler removes, and may recreate files;
//  - SIGKILL, and signals whose disposition was SIG_IGN at the first registration, are not
//    handled (a process that ignores SIGPIPE sees EPIPE on the write instead, and every writer
//    of results checks its writes);
//  - a fault the handler cannot run for (a stack overflow: there is no alternate signal stack)
//    ends the process without the line, as the kernel would.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>

namespace dualcap::master {

class SignalCleanup {
 public:
  // Installs the handlers (once per process; also done by the first registration). False when
  // they could not be installed.
  static bool install() noexcept;
  // A static string added to the report of a crashing FMU (nullptr: none), e.g. how to keep a
  // sweep going past one.
  static void set_crash_advice(const char* advice) noexcept;

  static constexpr std::size_t kMaxRegistered = 64;
  static constexpr std::size_t kMaxPathLength = 1024;
  static constexpr int kMaxSignalDepth = 32;

  // Registers an absolute path (a file or a directory tree) for removal at signal time.
  explicit SignalCleanup(const std::filesystem::path& path) noexcept;
  // Unregisters; does not remove anything (the owner does, before it lets go).
  ~SignalCleanup();
  SignalCleanup(const SignalCleanup&) = delete;
  SignalCleanup& operator=(const SignalCleanup&) = delete;

  [[nodiscard]] bool registered() const noexcept { return slot_ >= 0; }

 private:
  int slot_ = -1;  // index in the registry, -1 when not registered (table full, path too long)
};

// A child process sent SIGTERM (kill(2)) when a signal, a crash or an FMU's exit() ends this one,
// so that it does not outlive it. Unregister it (destroy this) before reaping the child: a pid
// that is reaped may be reused by another process.
class SignalTerminatedChild {
 public:
  static constexpr std::size_t kMaxRegistered = 16;

  explicit SignalTerminatedChild(pid_t pid) noexcept;
  ~SignalTerminatedChild();  // waits while terminate_all() or a handler is sending it SIGTERM

  // Sends every registered child SIGTERM now and unregisters it: an interrupted command that
  // stops in order (InterruptWatcher) ends its figure scripts this way instead of waiting.
  static void terminate_all() noexcept;
  SignalTerminatedChild(const SignalTerminatedChild&) = delete;
  SignalTerminatedChild& operator=(const SignalTerminatedChild&) = delete;

  [[nodiscard]] bool registered() const noexcept { return slot_ >= 0; }

 private:
  int slot_ = -1;
  pid_t pid_ = 0;
};

}  // namespace dualcap::master
