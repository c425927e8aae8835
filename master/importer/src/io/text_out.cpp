#include "dualcap/master/io/text_out.hpp"

#include <sys/stat.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "dualcap/master/io/atomic_file.hpp"

namespace dualcap::master {
namespace {

// A regular file is read once the run is over; anything else may have a reader waiting on
// each row (and a closed pipe must end the run at once, not a megabyte later).
bool regular_file(std::FILE* stream) {
  struct stat status {};
  return fstat(fileno(stream), &status) == 0 && S_ISREG(status.st_mode);
}

}  // namespace

std::size_t format_number(double value, std::span<char, 32> buffer) noexcept {
  // Without a precision std::to_chars gives the shortest text that std::from_chars (and
  // strtod) read back as the same double; at most 24 characters ("-2.2250738585072014e-308").
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return static_cast<std::size_t>(result.ptr - buffer.data());
}

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  return std::string(buffer.data(), format_number(value, std::span<char, 32>(buffer)));
}

TextOut::TextOut(AtomicFile& file) : TextOut(file.stream(), file.target().string()) {}

TextOut::TextOut(std::FILE* stream, std::string label)
    : out_(stream), label_(std::move(label)), buffer_(std::make_unique_for_overwrite<char[]>(kBlock)), each_row_(!regular_file(stream)) {}

void TextOut::put_quoted(std::string_view text) {
  put('"');
  for (std::size_t begin = 0;;) {
    const auto quote = text.find('"', begin);
    if (quote == std::string_view::npos) {
      put(text.substr(begin));
      break;
    }
    put(text.substr(begin, quote + 1 - begin));
    put('"');  // a quote inside a quoted field is doubled
    begin = quote + 1;
  }
  put('"');
}

void TextOut::put_large(std::string_view text) {
  write_block();
  if (text.size() <= kBlock) {
    put(text);
    return;
  }
  if (std::fwrite(text.data(), 1, text.size(), out_) != text.size()) fail();
}

void TextOut::write_block() {
  if (used_ == 0) return;
  const std::size_t size = std::exchange(used_, 0);
  if (std::fwrite(buffer_.get(), 1, size, out_) != size) fail();
  // A stream with its own buffer holds the tail of a row back: a reader waiting on the row
  // (and an error such as EPIPE) must see it now.
  if (each_row_ && std::fflush(out_) != 0) fail();
}

void TextOut::flush_stream() {
  write_block();
  if (std::fflush(out_) != 0 || std::ferror(out_) != 0) fail();
}

void TextOut::fail() const {
  throw std::runtime_error("cannot write " + label_ + ": " + std::generic_category().message(errno));
}

}  // namespace dualcap::master
