// The CLI's flag for each setting the library refuses by type (SettingError): the library
// names its settings in its own words, the command line says which flag to fix.
#pragma once

#include <string>
#include <string_view>

#include "dualcap/master/input/setting_error.hpp"

namespace dualcap::cli {

[[nodiscard]] constexpr std::string_view flag_of(master::Setting setting) noexcept {
  switch (setting) {
    case master::Setting::start_value: return "--set";
    case master::Setting::recorded: return "--variables";
    case master::Setting::refinement_signal: return "--refine-while";
    case master::Setting::refinement_step: return "--refine-step";
    case master::Setting::input_table: return "--input";
  }
  return "an option";
}

// "--set ode.x: ...": the error as the command line's user gives the setting.
[[nodiscard]] inline std::string with_flag(const master::SettingError& error) {
  return error.describe(flag_of(error.setting()));
}

}  // namespace dualcap::cli
