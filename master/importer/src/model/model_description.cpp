#include "dualcap/master/model/model_description.hpp"

namespace dualcap::master::model {

std::string_view to_string(VariableType type) noexcept {
  switch (type) {
    case VariableType::Real: return "Real";
    case VariableType::Integer: return "Integer";
    case VariableType::Boolean: return "Boolean";
    case VariableType::String: return "String";
    case VariableType::Enumeration: return "Enumeration";
  }
  return "?";
}

std::string_view to_string(Causality causality) noexcept {
  switch (causality) {
    case Causality::Parameter: return "parameter";
    case Causality::CalculatedParameter: return "calculatedParameter";
    case Causality::Input: return "input";
    case Causality::Output: return "output";
    case Causality::Local: return "local";
    case Causality::Independent: return "independent";
  }
  return "?";
}

std::string_view to_string(Variability variability) noexcept {
  switch (variability) {
    case Variability::Constant: return "constant";
    case Variability::Fixed: return "fixed";
    case Variability::Tunable: return "tunable";
    case Variability::Discrete: return "discrete";
    case Variability::Continuous: return "continuous";
  }
  return "?";
}

std::string_view to_string(Initial initial) noexcept {
  switch (initial) {
    case Initial::Exact: return "exact";
    case Initial::Approx: return "approx";
    case Initial::Calculated: return "calculated";
  }
  return "?";
}

std::string_view to_string(DependencyKind kind) noexcept {
  switch (kind) {
    case DependencyKind::Dependent: return "dependent";
    case DependencyKind::Constant: return "constant";
    case DependencyKind::Fixed: return "fixed";
    case DependencyKind::Tunable: return "tunable";
    case DependencyKind::Discrete: return "discrete";
  }
  return "?";
}

std::optional<Initial> ScalarVariable::effective_initial() const noexcept {
  if (causality == Causality::Input || causality == Causality::Independent) return std::nullopt;
  if (initial) return initial;
  // Defaults of FMI 2.0.5 section 2.2.7: constants and parameters are exact, the rest calculated.
  if (variability == Variability::Constant || causality == Causality::Parameter) {
    return Initial::Exact;
  }
  return Initial::Calculated;
}

void ModelDescription::index_names() {
  index_by_name.clear();
  for (std::size_t i = 0; i < variables.size(); ++i) index_by_name.emplace(variables[i].name, i);
}

std::optional<std::size_t> ModelDescription::index_of(std::string_view name) const {
  const auto it = index_by_name.find(name);
  if (it == index_by_name.end()) return std::nullopt;
  return it->second;
}

const ScalarVariable* ModelDescription::find(std::string_view name) const {
  const auto index = index_of(name);
  return index ? &variables[*index] : nullptr;
}

const SimpleType* ModelDescription::find_type(std::string_view name) const {
  for (const auto& type : type_definitions) {
    if (type.name == name) return &type;
  }
  return nullptr;
}

}  // namespace dualcap::master::model
