#include "dualcap/master/model/value_text.hpp"

#include <charconv>
#include <string>

namespace dualcap::master::model {

std::string_view trim(std::string_view text) noexcept {
  constexpr std::string_view blanks = " \t\r\n";
  const auto first = text.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(blanks);
  return text.substr(first, last - first + 1);
}

std::optional<Assignment> split_assignment(std::string_view text) noexcept {
  const auto equals = text.find('=');
  if (equals == std::string_view::npos) return std::nullopt;
  const std::string_view name = trim(text.substr(0, equals));
  if (name.empty()) return std::nullopt;
  return Assignment{name, text.substr(equals + 1)};
}

namespace {

std::string_view without_plus(std::string_view text) noexcept {
  // std::from_chars refuses a leading '+'; xs:double and humans write one.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') {
    text.remove_prefix(1);
  }
  return text;
}

}  // namespace

std::optional<double> parse_real(std::string_view text) noexcept {
  text = without_plus(trim(text));
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<std::string> real_range_problem(std::string_view text) {
  text = without_plus(trim(text));
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc::result_out_of_range || end != text.data() + text.size()) return std::nullopt;
  // from_chars leaves `value` alone on a range error: tell overflow from underflow by the exponent.
  const auto e = text.find_first_of("eE");
  const bool tiny = e != std::string_view::npos && e + 1 < text.size() && text[e + 1] == '-';
  return tiny ? std::string("is too close to zero for a double (smallest about 2.2e-308; write 0)")
              : std::string("is beyond the range of a double (largest about 1.8e308)");
}

std::optional<std::int32_t> parse_integer(std::string_view text) noexcept {
  text = without_plus(trim(text));
  if (text.empty()) return std::nullopt;
  std::int32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<bool> parse_boolean(std::string_view text) noexcept {
  text = trim(text);
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  return std::nullopt;
}

std::optional<Value> parse_value(VariableType type, std::string_view text) {
  switch (type) {
    case VariableType::Real:
      if (const auto v = parse_real(text)) return Value{*v};
      return std::nullopt;
    case VariableType::Integer:
    case VariableType::Enumeration:
      if (const auto v = parse_integer(text)) return Value{*v};
      return std::nullopt;
    case VariableType::Boolean:
      if (const auto v = parse_boolean(text)) return Value{*v};
      return std::nullopt;
    case VariableType::String:
      return Value{std::string(text)};
  }
  return std::nullopt;
}

}  // namespace dualcap::master::model

namespace dualcap::master::model {

std::string to_text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string to_text(const Value& value) {
  if (const auto* real = std::get_if<double>(&value)) return to_text(*real);
  if (const auto* integer = std::get_if<std::int32_t>(&value)) return std::to_string(*integer);
  if (const auto* boolean = std::get_if<bool>(&value)) return *boolean ? "true" : "false";
  return std::get<std::string>(value);
}

std::string in_quotes(std::string_view text) {
  std::string quoted;
  quoted.reserve(text.size() + 2);
  quoted += '"';
  quoted += text;
  quoted += '"';
  return quoted;
}

}  // namespace dualcap::master::model
