// Text helpers of the master's tests: numbers as printf writes them, fixtures edited in place.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace dualcap::master::testing {

// What printf("%.17g") writes: the reference for the CSV writer's and the CLI's numbers.
inline std::string printf_17g(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

// `text` with the first `from` replaced by `to`; std::logic_error when the fixture has no `from`.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("fixture lacks " + from);
  return text.replace(at, from.size(), to);
}

}  // namespace dualcap::master::testing
