// Results as CSV in the form of the FMI cross-check: a header with "time" and the channel names
// quoted exactly as in the model description, then one row per output point; numbers as the
// shortest text that reads back as the same double (locale-independent, bit for bit),
// booleans 0/1, strings quoted ("" for ").
//
// A file is written through AtomicFile: it replaces an existing file only once the run has
// started (on_start) and completed (on_end). A failed run leaves the file as it was and keeps
// its rows up to the failure in failed_run_name(file) ("out.failed.csv"); a run refused before
// it starts, or ended by a signal, leaves the file as it was and writes nothing. The rows go
// out through TextOut in large blocks, each checked; to a pipe or terminal every row is written
// and checked as it is made, so a closed standard output ends the run at once.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/master/io/text_out.hpp"
#include "dualcap/master/observer/observer.hpp"

namespace dualcap::master {

class CsvWriter final : public Observer {
 public:
  // Writes to `file` through a temporary beside it (throws std::runtime_error when it cannot).
  explicit CsvWriter(const std::filesystem::path& file);
  // Writes to a stream it does not own (e.g. stdout).
  explicit CsvWriter(std::FILE* stream, std::string label = "standard output");

  void on_start(std::span<const Channel> channels) override;
  void on_step(double time, const Sample& sample) override;
  // Flushes (a file: and renames it into place); throws std::runtime_error when anything could
  // not be written.
  void on_end(double time, RunEnd how) override;
  // Where a failed run's rows went (empty: the run did not fail, or wrote to a stream).
  [[nodiscard]] const std::filesystem::path& failed_rows() const noexcept { return failed_rows_; }

 private:
  std::unique_ptr<AtomicFile> owned_;
  TextOut out_;
  std::filesystem::path failed_rows_;
  bool started_ = false;
  std::size_t channel_count_ = 0;
};

}  // namespace dualcap::master
