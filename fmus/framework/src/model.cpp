#include "dualcap/fmu/model.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

#include "dualcap/fmu/fingerprint.hpp"
#include "dualcap/fmu/units.hpp"

namespace dualcap::fmu {

std::string_view to_string(Type t) {
  switch (t) {
    case Type::real: return "Real";
    case Type::integer: return "Integer";
    case Type::boolean: return "Boolean";
    case Type::string: return "String";
  }
  return "?";
}

std::string_view to_string(Causality c) {
  switch (c) {
    case Causality::parameter: return "parameter";
    case Causality::calculated_parameter: return "calculatedParameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
    case Causality::local: return "local";
  }
  return "?";
}

std::string_view to_string(Variability v) {
  switch (v) {
    case Variability::constant: return "constant";
    case Variability::fixed: return "fixed";
    case Variability::tunable: return "tunable";
    case Variability::discrete: return "discrete";
    case Variability::continuous: return "continuous";
  }
  return "?";
}

std::string_view to_string(Initial i) {
  switch (i) {
    case Initial::none: return "";
    case Initial::exact: return "exact";
    case Initial::approx: return "approx";
    case Initial::calculated: return "calculated";
  }
  return "?";
}

// ---- VariableBuilder

Variable& VariableBuilder::var() { return model_->variables_[vr_]; }

VariableBuilder& VariableBuilder::min(double v) {
  var().min = v;
  return *this;
}
VariableBuilder& VariableBuilder::max(double v) {
  var().max = v;
  return *this;
}
VariableBuilder& VariableBuilder::check(Check c) {
  var().check = c;
  return *this;
}
VariableBuilder& VariableBuilder::variability(Variability v) {
  var().variability = v;
  return *this;
}
VariableBuilder& VariableBuilder::library_field(std::string_view field) {
  var().library_field = field;
  return *this;
}
VariableBuilder& VariableBuilder::depends_on(std::span<const ValueReference> inputs) {
  auto& deps = var().dependencies;
  deps.insert(deps.end(), inputs.begin(), inputs.end());
  // The standard orders dependency indices by size, each once.
  std::sort(deps.begin(), deps.end());
  deps.erase(std::unique(deps.begin(), deps.end()), deps.end());
  return *this;
}

// ---- Model

Model::Model(ModelInfo info) : info_(std::move(info)) {}
Model::~Model() = default;

const Variable* Model::find(std::string_view name) const {
  for (const auto& v : variables_) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

VariableBuilder Model::add(Variable v) {
  v.vr = static_cast<ValueReference>(variables_.size());
  variables_.push_back(std::move(v));
  Variable& stored = variables_.back();
  if (stored.has_start) {
    if (stored.real) *stored.real = stored.start_real;
    if (stored.integer) *stored.integer = stored.start_integer;
    if (stored.boolean) *stored.boolean = stored.start_boolean;
    if (stored.string) *stored.string = stored.start_string;
  }
  return VariableBuilder(*this, stored.vr);
}

namespace {

Variable make(std::string name, Type type, Causality causality, Variability variability,
              Initial initial, std::string unit, std::string description) {
  Variable v;
  v.name = std::move(name);
  v.type = type;
  v.causality = causality;
  v.variability = variability;
  v.initial = initial;
  v.unit = std::move(unit);
  v.description = std::move(description);
  return v;
}

}  // namespace

VariableBuilder Model::parameter(std::string name, double& value, double start, std::string unit,
                                 std::string description) {
  Variable v = make(std::move(name), Type::real, Causality::parameter, Variability::fixed,
                    Initial::exact, std::move(unit), std::move(description));
  v.has_start = true;
  v.start_real = start;
  v.check = Check::finite;
  v.real = &value;
  return add(std::move(v));
}

VariableBuilder Model::parameter(std::string name, int& value, int start,
                                 std::string description) {
  Variable v = make(std::move(name), Type::integer, Causality::parameter, Variability::fixed,
                    Initial::exact, "", std::move(description));
  v.has_start = true;
  v.start_integer = start;
  v.integer = &value;
  return add(std::move(v));
}

VariableBuilder Model::parameter(std::string name, bool& value, bool start,
                                 std::string description) {
  Variable v = make(std::move(name), Type::boolean, Causality::parameter, Variability::fixed,
                    Initial::exact, "", std::move(description));
  v.has_start = true;
  v.start_boolean = start;
  v.boolean = &value;
  return add(std::move(v));
}

VariableBuilder Model::parameter(std::string name, std::string& value, std::string start,
                                 std::string description) {
  Variable v = make(std::move(name), Type::string, Causality::parameter, Variability::fixed,
                    Initial::exact, "", std::move(description));
  v.has_start = true;
  v.start_string = std::move(start);
  v.string = &value;
  return add(std::move(v));
}

VariableBuilder Model::input(std::string name, double& value, double start, std::string unit,
                             std::string description) {
  Variable v = make(std::move(name), Type::real, Causality::input, Variability::continuous,
                    Initial::none, std::move(unit), std::move(description));
  v.has_start = true;
  v.start_real = start;
  v.real = &value;
  return add(std::move(v));
}

VariableBuilder Model::input(std::string name, int& value, int start, std::string description) {
  Variable v = make(std::move(name), Type::integer, Causality::input, Variability::discrete,
                    Initial::none, "", std::move(description));
  v.has_start = true;
  v.start_integer = start;
  v.integer = &value;
  return add(std::move(v));
}

VariableBuilder Model::input(std::string name, bool& value, bool start, std::string description) {
  Variable v = make(std::move(name), Type::boolean, Causality::input, Variability::discrete,
                    Initial::none, "", std::move(description));
  v.has_start = true;
  v.start_boolean = start;
  v.boolean = &value;
  return add(std::move(v));
}

VariableBuilder Model::output(std::string name, double& value, std::string unit,
                              std::string description) {
  Variable v = make(std::move(name), Type::real, Causality::output, Variability::continuous,
                    Initial::calculated, std::move(unit), std::move(description));
  v.real = &value;
  value = 0.0;
  return add(std::move(v));
}

VariableBuilder Model::output(std::string name, int& value, std::string description) {
  Variable v = make(std::move(name), Type::integer, Causality::output, Variability::discrete,
                    Initial::calculated, "", std::move(description));
  v.integer = &value;
  value = 0;
  return add(std::move(v));
}

VariableBuilder Model::output(std::string name, bool& value, std::string description) {
  Variable v = make(std::move(name), Type::boolean, Causality::output, Variability::discrete,
                    Initial::calculated, "", std::move(description));
  v.boolean = &value;
  value = false;
  return add(std::move(v));
}

void Model::apply_start_values() {
  for (Variable& v : variables_) {
    if (v.real) *v.real = v.has_start ? v.start_real : 0.0;
    if (v.integer) *v.integer = v.has_start ? v.start_integer : 0;
    if (v.boolean) *v.boolean = v.has_start && v.start_boolean;
    if (v.string) *v.string = v.has_start ? v.start_string : std::string();
  }
}

namespace {

bool is_nondigit(char c) { return c == '_' || std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// FMI 2.0 §2.2.9, variableNamingConvention="structured", without quoted names:
//   identifier = B-name [arrayIndices] {"." B-name [arrayIndices]}
bool is_structured_name(std::string_view n) {
  std::size_t i = 0;
  for (;;) {
    if (i >= n.size() || !is_nondigit(n[i])) return false;
    while (i < n.size() && (is_nondigit(n[i]) || is_digit(n[i]))) ++i;
    if (i < n.size() && n[i] == '[') {
      ++i;
      for (;;) {
        if (i >= n.size() || !is_digit(n[i])) return false;
        while (i < n.size() && is_digit(n[i])) ++i;
        if (i < n.size() && n[i] == ',') {
          ++i;
          continue;
        }
        break;
      }
      if (i >= n.size() || n[i] != ']') return false;
      ++i;
    }
    if (i == n.size()) return true;
    if (n[i] != '.') return false;
    ++i;
  }
}

[[noreturn]] void bad_declaration(const Variable& v, std::string_view why) {
  throw std::logic_error("variable " + v.name + ": " + std::string(why));
}

}  // namespace

void Model::check_declarations() const {
  if (info_.model_identifier.empty() || !is_structured_name(info_.model_identifier) ||
      info_.model_identifier.find('.') != std::string::npos) {
    throw std::logic_error("model identifier must be a C identifier: '" +
                           info_.model_identifier + "'");
  }
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    const Variable& v = variables_[i];
    if (v.vr != i) bad_declaration(v, "value reference is not its index");
    if (!is_structured_name(v.name)) bad_declaration(v, "not a structured name");
    if (!names.insert(v.name).second) bad_declaration(v, "declared twice");
    if (v.description.empty()) bad_declaration(v, "has no description");
    if (!v.unit.empty() && find_unit(v.unit) == nullptr) bad_declaration(v, "unknown unit " + v.unit);
    if (!v.unit.empty() && v.type != Type::real) bad_declaration(v, "only Reals have units");
    const int storages = (v.real != nullptr) + (v.integer != nullptr) + (v.boolean != nullptr) +
                         (v.string != nullptr);
    const bool storage_matches = (v.type == Type::real && v.real) ||
                                 (v.type == Type::integer && v.integer) ||
                                 (v.type == Type::boolean && v.boolean) ||
                                 (v.type == Type::string && v.string);
    if (storages != 1 || !storage_matches) bad_declaration(v, "storage does not match its type");
    if (v.type != Type::real && v.variability == Variability::continuous) {
      bad_declaration(v, "only Reals can be continuous");
    }
    switch (v.causality) {
      case Causality::parameter:
        if (v.variability != Variability::fixed && v.variability != Variability::tunable) {
          bad_declaration(v, "a parameter must be fixed or tunable");
        }
        if (v.initial != Initial::exact || !v.has_start) {
          bad_declaration(v, "a parameter needs initial=exact and a start value");
        }
        break;
      case Causality::calculated_parameter:
        if (v.variability != Variability::fixed && v.variability != Variability::tunable) {
          bad_declaration(v, "a calculated parameter must be fixed or tunable");
        }
        if (v.initial == Initial::exact || v.initial == Initial::none) {
          bad_declaration(v, "a calculated parameter needs initial calculated or approx");
        }
        break;
      case Causality::input:
        if (v.initial != Initial::none) bad_declaration(v, "an input must not declare initial");
        if (!v.has_start) bad_declaration(v, "an input needs a start value");
        if (v.variability != Variability::discrete && v.variability != Variability::continuous) {
          bad_declaration(v, "an input must be discrete or continuous");
        }
        break;
      case Causality::output:
        if (v.variability == Variability::fixed || v.variability == Variability::tunable) {
          bad_declaration(v, "an output must be constant, discrete or continuous");
        }
        if (v.initial == Initial::calculated && v.has_start) {
          bad_declaration(v, "a calculated output must not have a start value");
        }
        if ((v.initial == Initial::exact || v.initial == Initial::approx) && !v.has_start) {
          bad_declaration(v, "an exact or approx output needs a start value");
        }
        break;
      case Causality::local: break;
    }
    if (!v.is_output() && !v.dependencies.empty()) bad_declaration(v, "only outputs have dependencies");
    for (const ValueReference d : v.dependencies) {
      if (d >= variables_.size() || !variables_[d].is_input()) {
        bad_declaration(v, "depends on a variable that is not an input");
      }
    }
    if ((v.min || v.max) && v.type != Type::real && v.type != Type::integer) {
      bad_declaration(v, "min/max only for Real and Integer");
    }
    if (v.has_start && (v.type == Type::real || v.type == Type::integer)) {
      const double s = v.type == Type::real ? v.start_real : v.start_integer;
      if ((v.min && s < *v.min) || (v.max && s > *v.max)) bad_declaration(v, "start outside min/max");
    }
  }
}

std::string indexed(std::string_view name, int index) {
  std::string out(name);
  out.append("[").append(std::to_string(index)).append("]");
  return out;
}

std::string value_text(const Variable& v) {
  switch (v.type) {
    case Type::real: return format_real(*v.real);
    case Type::integer: return std::to_string(*v.integer);
    case Type::boolean: return *v.boolean ? "true" : "false";
    case Type::string: return "\"" + *v.string + "\"";
  }
  return "?";
}

std::string describe_invalid_parameter(const Model& model, const FieldError& error) {
  for (const Variable& v : model.variables()) {
    if (v.library_field.empty() || v.library_field != error.field()) continue;
    return "invalid parameter " + v.name + " = " + value_text(v) + ": " + error.what();
  }
  return "invalid parameter: " + std::string(error.what());
}

}  // namespace dualcap::fmu
