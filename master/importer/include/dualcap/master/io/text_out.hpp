// Text results (CSV) written in large blocks: the rows of a run are formatted into one buffer
// and handed to the stream a block at a time, so formatting, not the system calls, is what a
// row costs. Every block is checked as it is written (std::runtime_error naming the target), so
// a full disk or a closed reader ends the run. A target that is not a regular file (a pipe, a
// terminal, a FIFO, a device) is written at the end of every row instead: a closed standard
// output then ends the run at the next row, and a reader sees each row as it is made.
// One thread at a time: CsvWriter hands its TextOut to its writer thread for the run's rows and
// takes it back once that thread is joined.
//
// Numbers are the shortest text that reads back as the same double (std::to_chars without a
// precision): exact, locale-independent, and 0.1 stays "0.1".
#pragma once

#include <cstddef>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace dualcap::master {

class AtomicFile;

// The shortest round-trip text of `value` into `buffer`, without locale; returns the length
// ("nan", "-nan", "inf", "-inf" for the values a run never writes).
std::size_t format_number(double value, std::span<char, 32> buffer) noexcept;
// The same as a string, for tests and messages.
[[nodiscard]] std::string format_number(double value);

class TextOut {
 public:
  static constexpr std::size_t kBlock = std::size_t{1} << 20;

  // Into `file`'s stream (not owned; the caller commits the file after flush()).
  explicit TextOut(AtomicFile& file);
  // Into a stream it does not own (e.g. stdout); `label` names it in errors.
  TextOut(std::FILE* stream, std::string label);
  TextOut(const TextOut&) = delete;
  TextOut& operator=(const TextOut&) = delete;
  TextOut(TextOut&&) noexcept = default;
  TextOut& operator=(TextOut&&) noexcept = default;
  ~TextOut() = default;  // unflushed text is dropped: a run that throws writes no partial block

  void put(std::string_view text) {
    if (text.size() > kBlock - used_) {
      put_large(text);
      return;
    }
    text.copy(buffer_.get() + used_, text.size());
    used_ += text.size();
  }
  void put(char c) {
    if (used_ == kBlock) write_block();
    buffer_[used_++] = c;
  }
  void put_number(double value) {
    if (kBlock - used_ < 32) write_block();
    used_ += format_number(value, std::span<char, 32>(buffer_.get() + used_, 32));
  }
  // "text" with every " doubled (RFC 4180).
  void put_quoted(std::string_view text);
  // The end of a row: the block is written when the target is not a regular file.
  void end_row() {
    put('\n');
    if (each_row_) write_block();
  }
  // Everything buffered to the stream (not fflush: the owner flushes or closes it).
  void flush() { write_block(); }
  // flush(), then fflush of the stream; for a stream the caller does not close.
  void flush_stream();
  // True when every row is written as it ends: the target is not a regular file.
  [[nodiscard]] bool each_row() const noexcept { return each_row_; }

 private:
  void put_large(std::string_view text);
  void write_block();
  [[noreturn]] void fail() const;

  std::FILE* out_ = nullptr;
  std::string label_;
  std::unique_ptr<char[]> buffer_;
  std::size_t used_ = 0;
  bool each_row_ = false;
};

}  // namespace dualcap::master
