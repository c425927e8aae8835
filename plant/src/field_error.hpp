// Internal: the one wording of a rejected parameter, "<field> must be <rule> (got <value>)",
// with the value in its shortest round-trip form.
#pragma once

#include <charconv>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dualcap::plant::detail {

[[noreturn]] inline void reject_field(std::string_view field, std::string_view rule, double value) {
  char digits[32];
  const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
  std::string text(field);
  text.append(" must be ").append(rule).append(" (got ").append(digits, end).append(")");
  throw std::invalid_argument(text);
}

}  // namespace dualcap::plant::detail
