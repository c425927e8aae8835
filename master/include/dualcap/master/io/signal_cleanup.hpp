// Paths removed when the process is ended by SIGINT, SIGTERM, SIGHUP or SIGPIPE: the unpacked FMUs
// (TempDir) and the not yet committed result files (AtomicFile). RAII cannot run when a signal
// ends the process, so every such path is also registered here while it lives.
//
// The registry is a small fixed table of lock-free slots: the one piece of process-wide mutable
// state of the master, because a signal handler can reach nothing else. A handler installed on
// the first registration removes every registered tree using only async-signal-safe calls
// (openat, getdents64, unlinkat, close), then restores the previous disposition of the signal
// and re-raises it, so the process still ends the way it would have without us (exit 128 + the
// signal, or the application's own handler). Limits, by design:
//  - at most kMaxRegistered paths are covered at once (more are still removed by RAII);
//  - removal descends kMaxSignalDepth levels; paths of kMaxPathLength bytes or more are not
//    registered;
//  - other threads keep running while the handler removes, and may recreate files;
//  - SIGKILL, and signals whose disposition was SIG_IGN at the first registration, are not
//    handled (a process that ignores SIGPIPE sees EPIPE on the write instead, and every writer
//    of results checks its writes).
#pragma once

#include <cstddef>
#include <filesystem>

namespace dualcap::master {

class SignalCleanup {
 public:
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

}  // namespace dualcap::master
