// The checks every physics library (plant, contact, controller) applies to its parameter and
// state values: each rejection is a dualcap::FieldError naming the field in the library's own
// spelling, the rule it breaks and the value. `prefix` names the struct the field belongs to
// ("tracking." + "speed_ratio"); NaN and infinities fail every check.
#pragma once

#include <cmath>
#include <string>
#include <string_view>

#include "dualcap/field_error.hpp"

namespace dualcap::checks {

[[noreturn]] inline void reject(std::string_view prefix, std::string_view field, std::string_view rule, double value) {
  throw FieldError(std::string(prefix).append(field), std::string(rule), value);
}

inline void require_finite(std::string_view prefix, std::string_view field, double value) {
  if (!std::isfinite(value)) reject(prefix, field, "finite", value);
}

inline void require_positive(std::string_view prefix, std::string_view field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) reject(prefix, field, "finite and > 0", value);
}

inline void require_non_negative(std::string_view prefix, std::string_view field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) reject(prefix, field, "finite and >= 0", value);
}

inline void require_in_closed(std::string_view prefix, std::string_view field, double value, double lo, double hi,
                              std::string_view rule) {
  if (!std::isfinite(value) || value < lo || value > hi) reject(prefix, field, rule, value);
}

// The same without a prefix (the field's whole name given).
[[noreturn]] inline void reject(std::string_view field, std::string_view rule, double value) { reject({}, field, rule, value); }
inline void require_finite(std::string_view field, double value) { require_finite({}, field, value); }
inline void require_positive(std::string_view field, double value) { require_positive({}, field, value); }
inline void require_non_negative(std::string_view field, double value) { require_non_negative({}, field, value); }

}  // namespace dualcap::checks
