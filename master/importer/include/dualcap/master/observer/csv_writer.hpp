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
//
// To a regular file the rows are formatted beside the run: formatting the numbers costs about
// as much as the simulation that makes them, and the run loop is single-threaded. on_step only
// copies the row's values into a preallocated block; a writer thread formats full blocks
// through the same TextOut and writes them. The blocks are few and fixed (kBlocks), so memory
// is bounded: when all are full the run waits for the writer. A write error on the writer
// thread is kept and thrown by the next on_step (or on_end) on the run's thread, with the
// message the run would have given without the thread; on_end waits for every row to be
// written before the file is committed; destroying the writer without on_end (a run that
// throws) stops and joins the thread and drops what was not yet written. The thread blocks the
// asynchronous signals, so they reach the run's thread as before (SignalCleanup removes the
// temporary file whichever thread takes them). If the thread cannot be started, the rows are
// formatted on the run's thread.
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dualcap/master/io/atomic_file.hpp"
#include "dualcap/master/io/text_out.hpp"
#include "dualcap/master/observer/observer.hpp"

namespace dualcap::master {

class CsvWriter final : public Observer {
 public:
  // Blocks of raw rows between the run and the writer thread, and each block's size: a few
  // hundred rows of a hundred channels, so the hand-over costs nothing beside the formatting.
  static constexpr std::size_t kBlocks = 3;
  static constexpr std::size_t kBlockBytes = std::size_t{256} << 10;
  // The writer thread's name (/proc/PID/task/TID/comm).
  static constexpr const char* kThreadName = "dualcap-csv";

  // Writes to `file` through a temporary beside it (throws std::runtime_error when it cannot).
  explicit CsvWriter(const std::filesystem::path& file);
  // Writes to a stream it does not own (e.g. stdout).
  explicit CsvWriter(std::FILE* stream, std::string label = "standard output");
  ~CsvWriter() override;  // joins the writer thread first; unwritten rows are dropped
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void on_start(std::span<const Channel> channels) override;
  // Throws std::runtime_error when rows could not be written (also an error the writer thread
  // met since the last call).
  void on_step(double time, const Sample& sample) override;
  // Flushes (a file: and renames it into place); throws std::runtime_error when anything could
  // not be written.
  void on_end(double time, RunEnd how) override;
  // Where a failed run's rows went (empty: the run did not fail, or wrote to a stream).
  [[nodiscard]] const std::filesystem::path& failed_rows() const noexcept { return failed_rows_; }
  // True while rows are formatted on a writer thread (between on_start and on_end, to a
  // regular file); for tests.
  [[nodiscard]] bool writes_beside_the_run() const noexcept { return thread_ != nullptr; }

 private:
  // The raw values of consecutive rows: for row r, values[r * width] is the time and
  // values[r * width + 1 + c] channel c's number (unused for a string channel, whose text is
  // appended to `text`, its end in `text_ends`). Reused from block to block: no allocation per
  // row once the strings have found their size.
  struct RowBlock {
    std::vector<double> values;
    std::string text;
    std::vector<std::size_t> text_ends;
    std::size_t rows = 0;
    std::size_t capacity = 0;  // rows

    void clear() noexcept {
      rows = 0;
      text.clear();
      text_ends.clear();
    }
  };
  class WriterThread;  // the writer thread and the blocks it shares with the run

  void copy_row(RowBlock& block, double time, const Sample& sample) const;
  // The one formatter: the rows of `block` into `out` (also used by the writer thread).
  static void format_rows(TextOut& out, const RowBlock& block, std::span<const unsigned char> is_string);

  std::unique_ptr<AtomicFile> owned_;
  TextOut out_;
  std::filesystem::path failed_rows_;
  bool started_ = false;
  std::size_t channel_count_ = 0;
  std::vector<std::size_t> slots_;        // per channel, its slot in the sample's numbers or strings
  std::vector<unsigned char> is_string_;  // per channel
  RowBlock row_;                          // one row, when formatted on the run's thread
  // Last: destroyed (stopped and joined) before the TextOut and the file it writes to.
  std::unique_ptr<WriterThread> thread_;
};

}  // namespace dualcap::master
