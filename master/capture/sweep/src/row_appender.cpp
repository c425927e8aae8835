#include "row_appender.hpp"

#include <cerrno>
#include <exception>
#include <system_error>
#include <utility>

namespace dualcap::sweep {

RowAppender::RowAppender(const std::filesystem::path& file, Progress& progress, std::function<void()> create_files)
    : file_name_(file), label_(file.string()), progress_(progress), create_files_(std::move(create_files)) {}

RowAppender::~RowAppender() {
  if (file_ != nullptr) std::fclose(file_);
}

void RowAppender::append(const RunRecord& record) {
  std::string line = format_row(record);
  line += '\n';
  append_line(line, !record.summary);
}

void RowAppender::append_line(const std::string& line, bool failed) {
  const std::lock_guard lock(mutex_);
  ++ran_;
  if (failed) ++failed_;
  progress_.advance(failed);
  if (!open() || !error_.empty()) return;
  // One write() per row (unbuffered): a signal ends the process before or after a row, never
  // inside one; a full disk may still cut one, which read_sweep_table() then drops.
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) {
    error_ = "cannot write " + label_ + ": " + std::generic_category().message(errno);
  }
}

void RowAppender::make_files() {
  const std::lock_guard lock(mutex_);
  if (create_files_) std::exchange(create_files_, nullptr)();
}

bool RowAppender::open() noexcept {
  if (file_ != nullptr) return true;
  if (!error_.empty()) return false;
  try {
    if (create_files_) std::exchange(create_files_, nullptr)();
  } catch (const std::exception& e) {
    error_ = e.what();
    return false;
  }
  file_ = std::fopen(file_name_.c_str(), "ae");  // e: not inherited by --isolate children
  if (file_ == nullptr) {
    error_ = "cannot open " + label_ + ": " + std::generic_category().message(errno);
    return false;
  }
  // Unbuffered: each row goes out in one write(), which a signal cannot cut in half.
  std::setvbuf(file_, nullptr, _IONBF, 0);
  return true;
}

}  // namespace dualcap::sweep
