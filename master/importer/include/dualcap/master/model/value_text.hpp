// Text <-> typed value, locale-independent (std::from_chars / std::to_chars), shared by the
// modelDescription parser, --set and the input CSV so that "1e-3", "INF" or "true" mean the
// same everywhere.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "dualcap/master/model/model_description.hpp"

namespace dualcap::master::model {

// Surrounding blanks are ignored. Real accepts a leading '+', "inf"/"INF" and "nan" (the caller
// decides whether a NaN is acceptable); Integer must fit in 32 bits; Boolean is true/false/1/0.
[[nodiscard]] std::optional<double> parse_real(std::string_view text) noexcept;
[[nodiscard]] std::optional<std::int32_t> parse_integer(std::string_view text) noexcept;
[[nodiscard]] std::optional<bool> parse_boolean(std::string_view text) noexcept;

// For a number that does not fit a double ("1e400", "1e-400"): why, for a message ("is beyond the
// range of a double (largest 1.8e308)"); nullopt for any other text, number or not.
[[nodiscard]] std::optional<std::string> real_range_problem(std::string_view text);

// A value of the given type; Enumeration values are integers. String is taken verbatim.
[[nodiscard]] std::optional<Value> parse_value(VariableType type, std::string_view text);

[[nodiscard]] std::string_view trim(std::string_view text) noexcept;

// NAME=VALUE (a --set, a grid or distribution line) split at its first '=', the name trimmed;
// nullopt without an '=' or without a name. The one place that reads the form. The value is as
// written (a String start value keeps its blanks); numbers are read trimmed by their parsers.
struct Assignment {
  std::string_view name;
  std::string_view value;
};
[[nodiscard]] std::optional<Assignment> split_assignment(std::string_view text) noexcept;

// The shortest text that reads back as the same double ("0.1", "1e-05"), for messages.
[[nodiscard]] std::string to_text(double value);
// A value as text: numbers as above, booleans true/false, strings verbatim.
[[nodiscard]] std::string to_text(const Value& value);
// "text" with double quotes around it, for messages that name a variable, an entry or a cell.
[[nodiscard]] std::string in_quotes(std::string_view text);

}  // namespace dualcap::master::model
