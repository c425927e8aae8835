// --set NAME=VALUE: start values applied before initialization, checked against the model so
// that a typo or a wrong type is refused before the FMU sees it.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "dualcap/master/fmi/instance.hpp"
#include "dualcap/master/model/model_description.hpp"

namespace dualcap::master {

struct StartValue {
  std::size_t variable = 0;  // index into ModelDescription::variables
  model::Value value;
};

// `text` for the variable `name`: Real (finite or +-inf, never NaN), Integer (32-bit),
// Boolean (true/false/1/0), Enumeration (an item name or value), String (verbatim); within
// min/max where declared. Only parameters, inputs, and non-constant variables with
// initial="exact"/"approx" can be set; outputs, calculated parameters, constants and the
// independent variable cannot. Throws SettingError (Setting::start_value, the variable's name).
[[nodiscard]] StartValue make_start_value(const model::ModelDescription& model, std::string_view name,
                                          std::string_view text);

// "NAME=VALUE" (split at the first '='), as make_start_value.
[[nodiscard]] StartValue parse_start_value(const model::ModelDescription& model, std::string_view assignment);

enum class StartPhase {
  Instantiated,    // before fmi2EnterInitializationMode: everything but inputs
  Initialization,  // in initialization mode: inputs
};

// Sets the values that belong to `phase`.
void apply_start_values(Instance& instance, std::span<const StartValue> values, StartPhase phase);

}  // namespace dualcap::master
