#include "validation.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dualcap::contact::detail {

void reject(std::string_view field, std::string_view requirement, double value) {
  // Shortest round-trip form, so the message shows exactly the value that was given.
  std::array<char, 32> text{};
  const auto written = std::to_chars(text.data(), text.data() + text.size(), value);
  std::string message(field);
  message += ' ';
  message += requirement;
  message += ", got ";
  message.append(text.data(), written.ptr);
  throw std::invalid_argument(message);
}

void require_non_negative(std::string_view field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) reject(field, "must be finite and >= 0", value);
}

void require_positive(std::string_view field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) reject(field, "must be finite and > 0", value);
}

}  // namespace dualcap::contact::detail
