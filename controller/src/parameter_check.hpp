// Parameter checks shared by the controller's validate() functions: every rejection names the
// field (with the caller's prefix, e.g. "tracking.") and the offending value.
#pragma once

#include <cmath>
#include <string>
#include <string_view>

#include "dualcap/field_error.hpp"

namespace dualcap::controller::detail {

[[noreturn]] inline void reject(std::string_view prefix, std::string_view field,
                                std::string_view requirement, double value) {
  throw FieldError(std::string(prefix).append(field), std::string(requirement), value);
}

inline void require_finite(std::string_view prefix, std::string_view field, double value) {
  if (!std::isfinite(value)) reject(prefix, field, "finite", value);
}

inline void require_positive(std::string_view prefix, std::string_view field, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) reject(prefix, field, "finite and > 0", value);
}

inline void require_non_negative(std::string_view prefix, std::string_view field, double value) {
  if (!std::isfinite(value) || !(value >= 0.0)) reject(prefix, field, "finite and >= 0", value);
}

inline void require_in_closed(std::string_view prefix, std::string_view field, double value,
                              double lo, double hi, std::string_view requirement) {
  if (!std::isfinite(value) || value < lo || value > hi) reject(prefix, field, requirement, value);
}

}  // namespace dualcap::controller::detail
