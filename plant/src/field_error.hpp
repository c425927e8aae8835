// Internal: the one way the plant library rejects a value (dualcap::FieldError).
#pragma once

#include <cmath>
#include <string>
#include <string_view>

#include "dualcap/field_error.hpp"

namespace dualcap::plant::detail {

[[noreturn]] inline void reject_field(std::string_view field, std::string_view rule, double value) {
  throw FieldError(std::string(field), std::string(rule), value);
}

inline void require_finite(std::string_view field, double value) {
  if (!std::isfinite(value)) reject_field(field, "finite", value);
}

}  // namespace dualcap::plant::detail
