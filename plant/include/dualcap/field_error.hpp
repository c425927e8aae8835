// A rejected parameter or state value, as a typed error shared by plant, contact and controller:
// the field it names (the library's own spelling, "links[2].mass", "tracking.speed_ratio") is a
// member, so a caller maps it to its own name (an FMI variable, a CLI flag) without reading the
// message. what() is "<field> must be <rule> (got <value>)", the value in its shortest
// round-trip form.
#pragma once

#include <charconv>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dualcap {

class FieldError : public std::invalid_argument {
 public:
  FieldError(std::string field, std::string rule, double value)
      : std::invalid_argument(format(field, rule, value)),
        field_(std::move(field)),
        rule_(std::move(rule)),
        value_(value) {}

  [[nodiscard]] const std::string& field() const noexcept { return field_; }
  [[nodiscard]] const std::string& rule() const noexcept { return rule_; }
  [[nodiscard]] double value() const noexcept { return value_; }
  // The same error under a longer field name ("tracking." + field).
  [[nodiscard]] FieldError prefixed(std::string_view prefix) const {
    return {std::string(prefix) + field_, rule_, value_};
  }

 private:
  static std::string format(std::string_view field, std::string_view rule, double value) {
    char digits[32];
    const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
    std::string text(field);
    text.append(" must be ").append(rule).append(" (got ").append(digits, end).append(")");
    return text;
  }

  std::string field_;
  std::string rule_;
  double value_;
};

}  // namespace dualcap
