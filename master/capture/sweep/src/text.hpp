// Small text helpers of the sweep library (private).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace dualcap::sweep::text {

[[nodiscard]] std::string_view trim(std::string_view text) noexcept;
// Fields between separators, each trimmed; "a,,b" gives an empty middle field.
[[nodiscard]] std::vector<std::string_view> split(std::string_view text, char separator);
// Lines without their '\n' (and a trailing '\r'); a final line without '\n' is included.
[[nodiscard]] std::vector<std::string_view> lines(std::string_view text);
// The shortest text that reads back as the same double, locale-independent.
[[nodiscard]] std::string number(double value);
// The whole file; std::runtime_error naming it when it cannot be read.
[[nodiscard]] std::string read_file(const std::filesystem::path& file);
// "..." with " doubled, and line breaks turned into spaces (one CSV row stays one line).
[[nodiscard]] std::string csv_quoted(std::string_view text);
// A CSV line split into fields, quotes removed ("" inside quotes is one ").
[[nodiscard]] std::vector<std::string> csv_fields(std::string_view line);
// Refuses line `line` of a design file: std::invalid_argument "source:line: reason".
[[noreturn]] void fail_at(std::string_view source, int line, const std::string& reason);
// The reason for a design file's line `name` that sets `variable`, which line `earlier_line`
// (`earlier_name`) sets already.
[[nodiscard]] std::string already_set(std::string_view name, std::string_view variable, std::string_view earlier_name,
                                      int earlier_line);

}  // namespace dualcap::sweep::text
