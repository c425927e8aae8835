#include "dualcap/master/observer/csv_writer.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <stdexcept>
#include <system_error>

namespace dualcap::master {

std::size_t format_number(double value, std::span<char, 32> buffer) noexcept {
  // std::to_chars with a precision is specified as printf's %.*g in the C locale.
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::general, 17);
  return static_cast<std::size_t>(result.ptr - buffer.data());
}

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  return std::string(buffer.data(), format_number(value, std::span<char, 32>(buffer)));
}

CsvWriter::CsvWriter(const std::filesystem::path& file)
    : owned_(std::make_unique<AtomicFile>(file)), out_(owned_->stream()), label_(file.string()) {}

CsvWriter::CsvWriter(std::FILE* stream, std::string label) : out_(stream), label_(std::move(label)) {}

void CsvWriter::put(std::string_view text) { std::fwrite(text.data(), 1, text.size(), out_); }

void CsvWriter::put_number(double value) {
  std::array<char, 32> buffer{};
  put({buffer.data(), format_number(value, std::span<char, 32>(buffer))});
}

void CsvWriter::put_quoted(std::string_view text) {
  put("\"");
  for (std::size_t begin = 0;;) {
    const auto quote = text.find('"', begin);
    if (quote == std::string_view::npos) {
      put(text.substr(begin));
      break;
    }
    put(text.substr(begin, quote + 1 - begin));
    put("\"");  // a quote inside a quoted field is doubled
    begin = quote + 1;
  }
  put("\"");
}

void CsvWriter::check_written() {
  if (std::ferror(out_) != 0) {
    throw std::runtime_error("cannot write " + label_ + ": " + std::generic_category().message(errno));
  }
}

void CsvWriter::on_start(std::span<const Channel> channels) {
  started_ = true;
  channel_count_ = channels.size();
  put_quoted("time");
  for (const auto& channel : channels) {
    put(",");
    put_quoted(channel.name);
  }
  put("\n");
  check_written();
}

void CsvWriter::on_step(double time, const Sample& sample) {
  put_number(time);
  for (std::size_t c = 0; c < channel_count_; ++c) {
    put(",");
    if (sample.channels[c].is_string()) {
      put_quoted(sample.string(c));
    } else {
      put_number(sample.number(c));
    }
  }
  put("\n");
  check_written();  // e.g. EPIPE from a closed reader (SIGPIPE ignored): stop the run now
}

void CsvWriter::on_end(double, RunEnd how) {
  if (owned_) {
    if (!started_ || owned_->committed()) return;
    if (how == RunEnd::Failed) {
      failed_rows_ = owned_->commit_failed_run();
    } else {
      owned_->commit();
    }
    return;
  }
  if (std::fflush(out_) != 0 || std::ferror(out_) != 0) {
    throw std::runtime_error("cannot write " + label_ + ": " + std::generic_category().message(errno));
  }
}

}  // namespace dualcap::master
