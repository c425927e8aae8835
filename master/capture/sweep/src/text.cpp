#include "text.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace dualcap::sweep::text {

std::string_view trim(std::string_view text) noexcept {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  const auto end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end + 1 - begin);
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> fields;
  for (;;) {
    const auto at = text.find(separator);
    fields.push_back(trim(text.substr(0, at)));
    if (at == std::string_view::npos) return fields;
    text.remove_prefix(at + 1);
  }
}

std::vector<std::string_view> lines(std::string_view text) {
  std::vector<std::string_view> result;
  while (!text.empty()) {
    const auto newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    result.push_back(line);
    if (newline == std::string_view::npos) break;
    text.remove_prefix(newline + 1);
  }
  return result;
}

std::string number(double value) {
  std::array<char, 32> buffer{};
  // The shortest text that reads back as the same double (std::to_chars without a precision):
  // exact, locale-independent, and 0.05 stays "0.05".
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string() + ": " + std::generic_category().message(errno));
  std::ostringstream content;
  content << in.rdbuf();
  std::string text = content.str();
  // A UTF-8 byte-order mark (spreadsheets and some editors write one) is not content: left in,
  // it would sit invisibly in the first name of a grid or header and in its messages.
  if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
  return text;
}

std::string csv_quoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') {
      out += "\"\"";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::vector<std::string> csv_fields(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

void fail_at(std::string_view source, int line, const std::string& reason) {
  throw std::invalid_argument(std::string(source) + ":" + std::to_string(line) + ": " + reason);
}

std::string already_set(std::string_view name, std::string_view variable, std::string_view earlier_name, int earlier_line) {
  const std::string line = "line " + std::to_string(earlier_line) + " (" + std::string(earlier_name) + ")";
  if (name == earlier_name) return std::string(name) + " already given on line " + std::to_string(earlier_line);
  if (variable == name) return std::string(name) + " is set already by " + line + ": give it once";
  return std::string(name) + " sets " + std::string(variable) + ", which " + line + " sets already: give it once";
}

}  // namespace dualcap::sweep::text
