// A result file that appears whole or not at all. The content goes to a temporary file beside
// the target (same directory, so the rename cannot cross file systems); commit() renames it over
// the target. Until then the target, if it exists, is left byte for byte as it was: a run that
// fails its checks, throws, or is ended by a signal (the temporary is registered with
// SignalCleanup) destroys nothing. Not committing removes the temporary (RAII).
//
// A target that is a symbolic link is followed: the file it names is replaced, the link stays.
// A target that exists and is not a regular file (a device such as /dev/null, a FIFO, a
// terminal, /dev/stdout) is written directly, never replaced: it then receives the content as
// it is written, and commit() only closes it.
//
// Every command writes its results through this class (or write_file_atomically).
#pragma once

#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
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

  // The temporary's stream, for fwrite/fprintf; valid until close() or commit().
  [[nodiscard]] std::FILE* stream() const noexcept { return stream_.get(); }
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }
  [[nodiscard]] bool committed() const noexcept { return committed_; }
  // True when the target is written directly (not a regular file: a device, a FIFO).
  [[nodiscard]] bool direct() const noexcept { return temporary_.empty(); }
  // Where the content goes until commit() (empty when direct()): for a library that writes to a
  // path (libmatio), after close(); commit() then renames what it wrote.
  [[nodiscard]] const std::filesystem::path& temporary() const noexcept { return temporary_; }

  // fwrite of all of `text`; std::runtime_error naming the target when the write fails.
  void write(std::string_view text);
  // std::runtime_error naming the target when an earlier write to stream() failed.
  void check() const;
  // Flushes, syncs and closes the temporary without putting it in place (several files that
  // belong together are all closed before any is committed); std::runtime_error naming the
  // target when any of it fails. Idempotent.
  void close();
  // close(), then renames over the target; std::runtime_error naming the target when any of it
  // fails (the temporary is then removed, the target left as it was).
  void commit();
  // As commit(), but puts the content at failed_run_name(target) and leaves the target as it
  // was: the rows of a failed run, kept without replacing an earlier good result. Returns that
  // path; empty for a direct target, which has received the content already and is only closed.
  std::filesystem::path commit_failed_run();

 private:
  void put_in_place(const std::filesystem::path& name);  // close(), then rename to `name`

  struct FileCloser {
    void operator()(std::FILE* file) const noexcept { std::fclose(file); }
  };
  std::filesystem::path target_;
  std::filesystem::path resolved_;   // the target with its symbolic links followed
  std::filesystem::path temporary_;  // empty when the target is written directly
  std::unique_ptr<std::FILE, FileCloser> stream_;
  std::optional<SignalCleanup> cleanup_;  // registered while the temporary exists
  bool committed_ = false;
};

// Where the rows of a failed run go instead of `output`: "out.csv" -> "out.failed.csv".
[[nodiscard]] std::filesystem::path failed_run_name(const std::filesystem::path& output);

// `content` as the whole of `target`, atomically (AtomicFile).
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

// Throws std::invalid_argument when `output` names the same file as one of `inputs` (also
// through another spelling or a link): writing the result would destroy what the run reads.
// `what` names the output in the message ("--output").
void refuse_output_naming_input(const std::filesystem::path& output, std::span<const std::filesystem::path> inputs,
                                std::string_view what);
inline void refuse_output_naming_input(const std::filesystem::path& output,
                                       std::initializer_list<std::filesystem::path> inputs, std::string_view what) {
  refuse_output_naming_input(output, std::span<const std::filesystem::path>(inputs.begin(), inputs.size()), what);
}
[[nodiscard]] bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace dualcap::master
