#include "validation.hpp"

#include <cmath>
#include <string>

#include "dualcap/field_error.hpp"

namespace dualcap::contact::detail {

void reject(std::string_view field, std::string_view requirement, double value) {
  throw FieldError(std::string(field), std::string(requirement), value);
}

void require_non_negative(std::string_view field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) reject(field, "finite and >= 0", value);
}

void require_positive(std::string_view field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) reject(field, "finite and > 0", value);
}

}  // namespace dualcap::contact::detail
