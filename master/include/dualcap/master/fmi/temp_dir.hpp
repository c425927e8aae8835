// A private temporary directory (mkdtemp, mode 0700) removed with everything in it when the
// object dies, when an exception unwinds past it, and when the process gets SIGINT or SIGTERM.
//
// Signal-time removal: every live TempDir is registered in a small fixed table; a handler
// installed on first use removes the registered trees using only async-signal-safe calls
// (openat, getdents64, unlinkat, close), then restores the previous disposition of the signal
// and re-raises it, so the process still ends the way it would have without us (or the
// application's own handler runs). Limits, by design:
//  - at most kMaxRegistered directories are covered at once (more are still removed by RAII);
//  - signal-time removal descends kMaxSignalDepth levels (the archive extractor refuses deeper
//    entries, so an FMU's own tree is always covered; files an FMU writes deeper are left);
//  - paths longer than kMaxPathLength bytes are not registered;
//  - other threads keep running while the handler removes, and may recreate files;
//  - SIGKILL, and signals whose disposition was SIG_IGN when the first TempDir was made, are
//    not handled.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

namespace dualcap::master {

class TempDir {
 public:
  static constexpr std::size_t kMaxRegistered = 64;
  static constexpr std::size_t kMaxPathLength = 1024;
  static constexpr int kMaxSignalDepth = 32;

  // Creates <parent>/<prefix>XXXXXX. An empty parent means $TMPDIR, or /tmp when unset.
  // Throws std::runtime_error naming the parent and the system's reason.
  explicit TempDir(std::string_view prefix = "dualcap-", const std::filesystem::path& parent = {});
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  TempDir(TempDir&&) = delete;
  TempDir& operator=(TempDir&&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  int slot_ = -1;  // index in the signal-time registry, -1 when not registered
};

}  // namespace dualcap::master
