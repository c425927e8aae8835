#include "dualcap/master/input/start_values.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

#include "dualcap/master/input/setting_error.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master {
namespace {

using model::Causality;
using model::VariableType;


void check_settable(const model::ScalarVariable& v) {
  const std::string why = [&]() -> std::string {
    switch (v.causality) {
      case Causality::Output: return "it is an output";
      case Causality::CalculatedParameter: return "it is a calculated parameter";
      case Causality::Independent: return "it is the independent variable";
      case Causality::Input:
      case Causality::Parameter: return {};
      case Causality::Local: break;
    }
    if (v.variability == model::Variability::Constant) return "it is a constant";
    const auto initial = v.effective_initial();
    if (initial == model::Initial::Calculated) return "it is calculated by the FMU (initial=\"calculated\")";
    return {};
  }();
  if (!why.empty()) {
    throw SettingError(Setting::start_value, v.name,
                       "cannot set " + model::in_quotes(v.name) + ", " + why +
                           "; only parameters, inputs and variables with initial=\"exact\" or \"approx\" can be set");
  }
}

}  // namespace

StartValue make_start_value(const model::ModelDescription& model, std::string_view name, std::string_view text) {
  const auto index = model.index_of(name);
  if (!index) {
    throw SettingError(Setting::start_value, std::string(name),
                       "no variable named " + model::in_quotes(name) + " in model " + model::in_quotes(model.model_name));
  }
  const auto& v = model.variables[*index];
  check_settable(v);
  const auto refused = [&](const std::string& why) { return SettingError(Setting::start_value, v.name, why); };
  auto bad = [&](const std::string& expected) { return refused(model::in_quotes(text) + " is not " + expected); };
  StartValue start{*index, {}};
  switch (v.type) {
    case VariableType::Real: {
      const auto value = model::parse_real(text);
      if (const auto range = model::real_range_problem(text)) {
        throw refused(model::in_quotes(text) + " " + *range);
      }
      if (!value || std::isnan(*value)) throw bad("a number (Real)");
      start.value = *value;
      break;
    }
    case VariableType::Integer: {
      const auto value = model::parse_integer(text);
      if (!value) throw bad("a 32-bit integer (Integer)");
      start.value = *value;
      break;
    }
    case VariableType::Boolean: {
      const auto value = model::parse_boolean(text);
      if (!value) throw bad("a Boolean (true, false, 1 or 0)");
      start.value = *value;
      break;
    }
    case VariableType::Enumeration: {
      // By item name or by item value; the parser made sure the declared type exists.
      const auto* type = model.find_type(v.declared_type);
      const auto number = model::parse_integer(text);
      std::optional<std::int32_t> value;
      std::string items;
      for (const auto& item : type->items) {
        if (item.name == model::trim(text) || (number && item.value == *number)) value = item.value;
        items += (items.empty() ? "" : ", ") + item.name + "=" + std::to_string(item.value);
      }
      if (!value) throw bad("an item of the enumeration " + model::in_quotes(v.declared_type) + " (" + items + ")");
      start.value = *value;
      break;
    }
    case VariableType::String:
      start.value = std::string(text);
      break;
  }
  if (v.type == VariableType::Real || v.type == VariableType::Integer) {
    const double x = v.type == VariableType::Real ? std::get<double>(start.value)
                                                  : static_cast<double>(std::get<std::int32_t>(start.value));
    if (v.min && x < *v.min) {
      throw refused(model::in_quotes(text) + " is below the minimum " + model::to_text(*v.min));
    }
    if (v.max && x > *v.max) {
      throw refused(model::in_quotes(text) + " is above the maximum " + model::to_text(*v.max));
    }
  }
  return start;
}

StartValue parse_start_value(const model::ModelDescription& model, std::string_view assignment) {
  const auto split = model::split_assignment(assignment);
  if (!split) throw SettingError(Setting::start_value, "", model::in_quotes(assignment) + " is not NAME=VALUE");
  return make_start_value(model, split->name, split->value);
}

void apply_start_values(Instance& instance, std::span<const StartValue> values, StartPhase phase) {
  const auto& variables = instance.model().variables;
  for (const auto& start : values) {
    const auto& v = variables[start.variable];
    const bool is_input = v.causality == Causality::Input;
    if (is_input != (phase == StartPhase::Initialization)) continue;
    const Instance::ValueReference vr[] = {v.value_reference};
    std::visit(
        [&](const auto& value) {
          using T = std::decay_t<decltype(value)>;
          if constexpr (std::is_same_v<T, double>) {
            const double x[] = {value};
            instance.set_real(vr, x);
          } else if constexpr (std::is_same_v<T, std::int32_t>) {
            const int x[] = {value};
            instance.set_integer(vr, x);
          } else if constexpr (std::is_same_v<T, bool>) {
            const fmi2::fmi2Boolean x[] = {value ? fmi2::fmi2True : fmi2::fmi2False};
            instance.set_boolean(vr, x);
          } else {
            const fmi2::fmi2String x[] = {value.c_str()};
            instance.set_string(vr, x);
          }
        },
        start.value);
  }
}

}  // namespace dualcap::master
