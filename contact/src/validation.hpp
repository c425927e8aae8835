// Parameter checks shared by the contact library's validate() functions (private header).
#pragma once

#include <string_view>

namespace dualcap::contact::detail {

// Throws dualcap::FieldError "<field> must be <requirement> (got <value>)".
[[noreturn]] void reject(std::string_view field, std::string_view requirement, double value);

// NaN and infinities fail both checks.
void require_non_negative(std::string_view field, double value);
void require_positive(std::string_view field, double value);

}  // namespace dualcap::contact::detail
