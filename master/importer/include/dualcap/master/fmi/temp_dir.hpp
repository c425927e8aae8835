// A private temporary directory (mkdtemp, mode 0700) removed with everything in it when the
// object dies, when an exception unwinds past it, and when the process gets SIGINT, SIGTERM,
// SIGHUP, SIGPIPE or SIGQUIT, or an FMU crashes or exits inside an FMI call
// (io/signal_cleanup.hpp: the registry, the handlers and their limits; the
// archive extractor refuses entries deeper than kMaxSignalDepth, so an FMU's own tree is always
// covered).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

#include "dualcap/master/io/signal_cleanup.hpp"

namespace dualcap::master {

class TempDir {
 public:
  static constexpr std::size_t kMaxRegistered = SignalCleanup::kMaxRegistered;
  static constexpr std::size_t kMaxPathLength = SignalCleanup::kMaxPathLength;
  static constexpr int kMaxSignalDepth = SignalCleanup::kMaxSignalDepth;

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
  SignalCleanup cleanup_;  // after path_: registered once the directory exists
};

}  // namespace dualcap::master
