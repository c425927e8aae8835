// A result file that appears whole or not at all. The content goes to a temporary file beside
// the target (same directory, so the rename cannot cross file systems); commit() renames it over
// the target. Until then the target, if it exists, is left byte for byte as it was: a run that
// fails its checks, throws, or is ended by a signal (the temporary is registered with
// SignalCleanup) destroys nothing. Not committing removes the temporary (RAII).
//
// Every command writes its results through this class (or write_file_atomically).
#pragma once

#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "dualcap/master/io/signal_cleanup.hpp"

namespace dualcap::master {

class AtomicFile {
 public:
  // Creates the temporary beside `target`; std::runtime_error naming the target when it cannot
  // (no such directory, no permission, the target is a directory).
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // The temporary's stream, for fwrite/fprintf; valid until commit().
  [[nodiscard]] std::FILE* stream() const noexcept { return stream_.get(); }
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }
  [[nodiscard]] bool committed() const noexcept { return committed_; }

  // fwrite of all of `text`; std::runtime_error naming the target when the write fails.
  void write(std::string_view text);
  // std::runtime_error naming the target when an earlier write to stream() failed.
  void check() const;
  // Flushes, syncs, closes and renames over the target; std::runtime_error naming the target
  // when any of it fails (the temporary is then removed, the target left as it was).
  void commit();

 private:
  struct FileCloser {
    void operator()(std::FILE* file) const noexcept { std::fclose(file); }
  };
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::unique_ptr<std::FILE, FileCloser> stream_;
  std::optional<SignalCleanup> cleanup_;  // registered while the temporary exists
  bool committed_ = false;
};

// `content` as the whole of `target`, atomically (AtomicFile).
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

// Throws std::invalid_argument when `output` names the same file as one of `inputs` (also
// through another spelling or a link): writing the result would destroy what the run reads.
// `what` names the output in the message ("--output").
void refuse_output_naming_input(const std::filesystem::path& output, std::initializer_list<std::filesystem::path> inputs,
                                std::string_view what);
[[nodiscard]] bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace dualcap::master
