// sweep.csv, appended to row by row by the workers of a sweep as each run finishes, so that an
// interrupted sweep loses only the runs in flight. A new sweep's files (sweep.json and the header)
// are made only when its first run is recorded: a sweep that cannot start (no engine, a bad
// --system) or is stopped before any run finished leaves the directory as it was, so the same
// command, fixed, is not refused for a header-only table. Private to the sweep library.
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>

#include "dualcap/sweep/progress.hpp"
#include "dualcap/sweep/sweep_table.hpp"

namespace dualcap::sweep {

class RowAppender {
 public:
  // `create_files`: makes sweep.json and the header of a new table (empty for --resume).
  RowAppender(const std::filesystem::path& file, Progress& progress, std::function<void()> create_files);
  ~RowAppender();
  RowAppender(const RowAppender&) = delete;
  RowAppender& operator=(const RowAppender&) = delete;

  void append(const RunRecord& record);
  // A row formatted elsewhere (an --isolate child), with its line break. Never throws (it runs
  // on the workers): an I/O error is kept for error().
  void append_line(const std::string& line, bool failed);
  // Makes the files of a new sweep even without a row (a shard without runs); may throw.
  void make_files();
  [[nodiscard]] std::size_t ran() const { return ran_; }
  [[nodiscard]] std::size_t failed() const { return failed_; }
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  bool open() noexcept;

  std::filesystem::path file_name_;
  std::FILE* file_ = nullptr;
  std::string label_;
  Progress& progress_;
  std::function<void()> create_files_;
  std::mutex mutex_;
  std::size_t ran_ = 0;
  std::size_t failed_ = 0;
  std::string error_;
};

}  // namespace dualcap::sweep
