// A setting of a run refused by the library, as a typed error: which setting, the name it was
// given for (a variable, a file; may be empty) and why. The library does not know how a front
// end spells its settings: what() uses the library's own names ("start value ode.x: ..."), and
// the CLI describes the same error with its flag ("--set ode.x: ...") without reading the text.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace dualcap::master {

enum class Setting : std::uint8_t {
  start_value,        // a start value given for a variable (NAME=VALUE)
  recorded,           // the names of the variables to record
  refinement_signal,  // a Boolean signal that turns on the finer step
  refinement_step,    // the finer communication step
  input_table,        // the table that drives a single FMU's inputs
};

// The library's name of a setting, as what() shows it.
[[nodiscard]] constexpr std::string_view to_string(Setting setting) noexcept {
  switch (setting) {
    case Setting::start_value: return "start value";
    case Setting::recorded: return "recorded variables";
    case Setting::refinement_signal: return "refinement signal";
    case Setting::refinement_step: return "refinement step";
    case Setting::input_table: return "input table";
  }
  return "setting";
}

class SettingError : public std::invalid_argument {
 public:
  SettingError(Setting setting, std::string subject, std::string reason)
      : std::invalid_argument(format(to_string(setting), subject, reason)),
        setting_(setting),
        subject_(std::move(subject)),
        reason_(std::move(reason)) {}

  [[nodiscard]] Setting setting() const noexcept { return setting_; }
  [[nodiscard]] const std::string& subject() const noexcept { return subject_; }
  [[nodiscard]] const std::string& reason() const noexcept { return reason_; }
  // "<setting_name>[ <subject>]: <reason>": what() with the setting named as the caller calls it.
  [[nodiscard]] std::string describe(std::string_view setting_name) const {
    return format(setting_name, subject_, reason_);
  }

 private:
  static std::string format(std::string_view name, std::string_view subject, std::string_view reason) {
    std::string text(name);
    if (!subject.empty()) text.append(" ").append(subject);
    return text.append(": ").append(reason);
  }

  Setting setting_;
  std::string subject_;
  std::string reason_;
};

}  // namespace dualcap::master
