// Text helpers of the master's tests: numbers as the CSV writes them, fixtures edited in place.
#pragma once

#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace dualcap::master::testing {

// The shortest text that reads back as `value` (std::to_chars without a precision): the
// reference for the CSV writer's and the CLI's numbers.
inline std::string shortest_text(double value) {
  char buffer[64];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

// `text` with the first `from` replaced by `to`; std::logic_error when the fixture has no `from`.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("fixture lacks " + from);
  return text.replace(at, from.size(), to);
}

}  // namespace dualcap::master::testing
