#include "dualcap/master/model/parse_model_description.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master::model {
namespace {

using tinyxml2::XMLElement;


int line_of(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

bool is_c_identifier(std::string_view name) {
  if (name.empty()) return false;
  const auto first = static_cast<unsigned char>(name.front());
  if (!(std::isalpha(first) || first == '_')) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return std::isalnum(u) || u == '_';
  });
}

class Parser {
 public:
  explicit Parser(std::string_view source) : source_(source) {}

  ModelDescription parse(std::string_view xml);

 private:
  [[noreturn]] void fail(int line, const std::string& reason) const {
    std::string message(source_);
    if (line > 0) message += ":" + std::to_string(line);
    message += ": " + reason;
    throw LoadError(message);
  }
  [[noreturn]] void fail(const XMLElement& element, const std::string& reason) const {
    fail(element.GetLineNum(), reason);
  }

  // ---- attributes
  std::string text(const XMLElement& element, const char* name, std::string fallback = {}) const {
    const char* value = element.Attribute(name);
    return value != nullptr ? std::string(value) : fallback;
  }
  std::string required(const XMLElement& element, const char* name) const {
    const char* value = element.Attribute(name);
    if (value == nullptr) {
      fail(element, "<" + std::string(element.Name()) + "> lacks the required attribute " + name);
    }
    return value;
  }
  std::optional<double> real(const XMLElement& element, const char* name) const {
    const char* value = element.Attribute(name);
    if (value == nullptr) return std::nullopt;
    const auto parsed = parse_real(value);
    if (!parsed) fail(element, std::string(name) + "=" + in_quotes(value) + " is not a number");
    return parsed;
  }
  std::optional<std::uint64_t> unsigned_integer(const XMLElement& element, const char* name) const {
    const char* value = element.Attribute(name);
    if (value == nullptr) return std::nullopt;
    const std::string_view digits = trim(value);
    std::uint64_t parsed = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), parsed);
    if (digits.empty() || error != std::errc{} || end != digits.data() + digits.size()) {
      fail(element, std::string(name) + "=" + in_quotes(value) + " is not a non-negative integer");
    }
    return parsed;
  }
  std::optional<std::int32_t> integer(const XMLElement& element, const char* name) const {
    const char* value = element.Attribute(name);
    if (value == nullptr) return std::nullopt;
    const auto parsed = parse_integer(value);
    if (!parsed) fail(element, std::string(name) + "=" + in_quotes(value) + " is not a 32-bit integer");
    return parsed;
  }
  bool boolean(const XMLElement& element, const char* name, bool fallback) const {
    const char* value = element.Attribute(name);
    if (value == nullptr) return fallback;
    const auto parsed = parse_boolean(value);
    if (!parsed) fail(element, std::string(name) + "=" + in_quotes(value) + " is not true or false");
    return *parsed;
  }

  // ---- sections
  CoSimulationCapabilities parse_co_simulation(const XMLElement& element) const;
  void parse_units(const XMLElement& element, ModelDescription& model) const;
  void parse_types(const XMLElement& element, ModelDescription& model) const;
  void parse_default_experiment(const XMLElement& element, ModelDescription& model) const;
  ScalarVariable parse_variable(const XMLElement& element, const ModelDescription& model) const;
  void check_variable(const ScalarVariable& variable) const;
  void check_value_references(const ModelDescription& model) const;
  std::vector<Unknown> parse_unknowns(const XMLElement& list, std::size_t variable_count) const;
  void check_model_structure(const ModelDescription& model, const XMLElement& structure) const;

  std::string_view source_;
};

Causality parse_causality(std::string_view text, bool& ok) {
  ok = true;
  if (text == "parameter") return Causality::Parameter;
  if (text == "calculatedParameter") return Causality::CalculatedParameter;
  if (text == "input") return Causality::Input;
  if (text == "output") return Causality::Output;
  if (text == "local") return Causality::Local;
  if (text == "independent") return Causality::Independent;
  ok = false;
  return Causality::Local;
}

Variability parse_variability(std::string_view text, bool& ok) {
  ok = true;
  if (text == "constant") return Variability::Constant;
  if (text == "fixed") return Variability::Fixed;
  if (text == "tunable") return Variability::Tunable;
  if (text == "discrete") return Variability::Discrete;
  if (text == "continuous") return Variability::Continuous;
  ok = false;
  return Variability::Continuous;
}

Initial parse_initial(std::string_view text, bool& ok) {
  ok = true;
  if (text == "exact") return Initial::Exact;
  if (text == "approx") return Initial::Approx;
  if (text == "calculated") return Initial::Calculated;
  ok = false;
  return Initial::Calculated;
}

std::optional<VariableType> parse_type_name(std::string_view name) {
  if (name == "Real") return VariableType::Real;
  if (name == "Integer") return VariableType::Integer;
  if (name == "Boolean") return VariableType::Boolean;
  if (name == "String") return VariableType::String;
  if (name == "Enumeration") return VariableType::Enumeration;
  return std::nullopt;
}

CoSimulationCapabilities Parser::parse_co_simulation(const XMLElement& element) const {
  CoSimulationCapabilities cs;
  cs.model_identifier = required(element, "modelIdentifier");
  // The binary's file name is built from it: anything but a C identifier could walk out of
  // binaries/linux64/ (and the standard requires a C identifier anyway).
  if (!is_c_identifier(cs.model_identifier)) {
    fail(element, "modelIdentifier=" + in_quotes(cs.model_identifier) + " is not a C identifier");
  }
  cs.needs_execution_tool = boolean(element, "needsExecutionTool", false);
  cs.can_handle_variable_communication_step_size =
      boolean(element, "canHandleVariableCommunicationStepSize", false);
  cs.can_interpolate_inputs = boolean(element, "canInterpolateInputs", false);
  cs.max_output_derivative_order =
      static_cast<unsigned>(unsigned_integer(element, "maxOutputDerivativeOrder").value_or(0));
  cs.can_run_asynchronuously = boolean(element, "canRunAsynchronuously", false);
  cs.can_be_instantiated_only_once_per_process =
      boolean(element, "canBeInstantiatedOnlyOncePerProcess", false);
  cs.can_not_use_memory_management_functions =
      boolean(element, "canNotUseMemoryManagementFunctions", false);
  cs.can_get_and_set_fmu_state = boolean(element, "canGetAndSetFMUstate", false);
  cs.can_serialize_fmu_state = boolean(element, "canSerializeFMUstate", false);
  cs.provides_directional_derivative = boolean(element, "providesDirectionalDerivative", false);
  return cs;
}

void Parser::parse_units(const XMLElement& element, ModelDescription& model) const {
  for (const XMLElement* u = element.FirstChildElement("Unit"); u; u = u->NextSiblingElement("Unit")) {
    Unit unit;
    unit.name = required(*u, "name");
    for (const auto& existing : model.units) {
      if (existing.name == unit.name) fail(*u, "duplicate unit " + in_quotes(unit.name));
    }
    if (const XMLElement* b = u->FirstChildElement("BaseUnit")) {
      BaseUnit base;
      base.kg = integer(*b, "kg").value_or(0);
      base.m = integer(*b, "m").value_or(0);
      base.s = integer(*b, "s").value_or(0);
      base.A = integer(*b, "A").value_or(0);
      base.K = integer(*b, "K").value_or(0);
      base.mol = integer(*b, "mol").value_or(0);
      base.cd = integer(*b, "cd").value_or(0);
      base.rad = integer(*b, "rad").value_or(0);
      base.factor = real(*b, "factor").value_or(1.0);
      base.offset = real(*b, "offset").value_or(0.0);
      unit.base_unit = base;
    }
    for (const XMLElement* d = u->FirstChildElement("DisplayUnit"); d;
         d = d->NextSiblingElement("DisplayUnit")) {
      unit.display_units.push_back(
          {required(*d, "name"), real(*d, "factor").value_or(1.0), real(*d, "offset").value_or(0.0)});
    }
    model.units.push_back(std::move(unit));
  }
}

void Parser::parse_types(const XMLElement& element, ModelDescription& model) const {
  for (const XMLElement* s = element.FirstChildElement("SimpleType"); s;
       s = s->NextSiblingElement("SimpleType")) {
    SimpleType type;
    type.name = required(*s, "name");
    if (model.find_type(type.name) != nullptr) fail(*s, "duplicate type " + in_quotes(type.name));
    type.description = text(*s, "description");
    const XMLElement* t = s->FirstChildElement();
    const auto kind = t ? parse_type_name(t->Name()) : std::nullopt;
    if (!kind) fail(*s, "SimpleType " + in_quotes(type.name) + " has no Real/Integer/Boolean/String/Enumeration element");
    type.type = *kind;
    type.quantity = text(*t, "quantity");
    type.unit = text(*t, "unit");
    type.display_unit = text(*t, "displayUnit");
    type.relative_quantity = boolean(*t, "relativeQuantity", false);
    type.unbounded = boolean(*t, "unbounded", false);
    type.min = real(*t, "min");
    type.max = real(*t, "max");
    type.nominal = real(*t, "nominal");
    for (const XMLElement* item = t->FirstChildElement("Item"); item;
         item = item->NextSiblingElement("Item")) {
      const auto value = integer(*item, "value");
      if (!value) fail(*item, "enumeration item lacks the required attribute value");
      type.items.push_back({required(*item, "name"), *value, text(*item, "description")});
    }
    if (type.type == VariableType::Enumeration && type.items.empty()) {
      fail(*t, "Enumeration " + in_quotes(type.name) + " has no Item");
    }
    model.type_definitions.push_back(std::move(type));
  }
}

void Parser::parse_default_experiment(const XMLElement& element, ModelDescription& model) const {
  auto& de = model.default_experiment;
  de.start_time = real(element, "startTime");
  de.stop_time = real(element, "stopTime");
  de.tolerance = real(element, "tolerance");
  de.step_size = real(element, "stepSize");
  auto finite = [&](const std::optional<double>& v, const char* name) {
    if (v && !std::isfinite(*v)) fail(element, std::string(name) + " must be finite");
  };
  finite(de.start_time, "startTime");
  finite(de.stop_time, "stopTime");
  finite(de.tolerance, "tolerance");
  finite(de.step_size, "stepSize");
  if (de.step_size && *de.step_size <= 0.0) fail(element, "stepSize must be > 0");
  if (de.tolerance && *de.tolerance <= 0.0) fail(element, "tolerance must be > 0");
  if (de.start_time && de.stop_time && *de.stop_time < *de.start_time) {
    fail(element, "stopTime is before startTime");
  }
}

ScalarVariable Parser::parse_variable(const XMLElement& element, const ModelDescription& model) const {
  ScalarVariable v;
  v.line = element.GetLineNum();
  v.name = required(element, "name");
  const std::string where = "variable " + in_quotes(v.name);
  const auto vr = unsigned_integer(element, "valueReference");
  if (!vr) fail(element, where + " lacks the required attribute valueReference");
  if (*vr > std::numeric_limits<ValueReference>::max()) fail(element, where + ": valueReference out of range");
  v.value_reference = static_cast<ValueReference>(*vr);
  v.description = text(element, "description");
  bool ok = true;
  if (const char* c = element.Attribute("causality")) {
    v.causality = parse_causality(c, ok);
    if (!ok) fail(element, where + ": unknown causality " + in_quotes(c));
  }
  const char* variability = element.Attribute("variability");
  if (variability != nullptr) {
    v.variability = parse_variability(variability, ok);
    if (!ok) fail(element, where + ": unknown variability " + in_quotes(variability));
  }
  if (const char* i = element.Attribute("initial")) {
    v.initial = parse_initial(i, ok);
    if (!ok) fail(element, where + ": unknown initial " + in_quotes(i));
  }
  v.can_handle_multiple_set_per_time_instant =
      boolean(element, "canHandleMultipleSetPerTimeInstant", true);

  const XMLElement* typed = nullptr;
  for (const XMLElement* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
    if (parse_type_name(child->Name())) {
      if (typed != nullptr) fail(*child, where + " has more than one type element");
      typed = child;
    }
  }
  if (typed == nullptr) fail(element, where + " has no Real/Integer/Boolean/String/Enumeration element");
  v.type = *parse_type_name(typed->Name());
  // The XSD default is "continuous", but only Real variables can be continuous; a non-Real
  // variable without the attribute is read as discrete, the only variability it could mean.
  if (variability == nullptr && v.type != VariableType::Real) v.variability = Variability::Discrete;

  v.declared_type = text(*typed, "declaredType");
  const SimpleType* declared = nullptr;
  if (!v.declared_type.empty()) {
    declared = model.find_type(v.declared_type);
    if (declared == nullptr) fail(*typed, where + ": unknown declaredType " + in_quotes(v.declared_type));
    if (declared->type != v.type) {
      fail(*typed, where + " is " + std::string(to_string(v.type)) + " but its declaredType " +
                       in_quotes(v.declared_type) + " is " + std::string(to_string(declared->type)));
    }
  } else if (v.type == VariableType::Enumeration) {
    fail(*typed, where + ": an Enumeration needs a declaredType");
  }

  v.quantity = text(*typed, "quantity", declared ? declared->quantity : std::string{});
  v.unit = text(*typed, "unit", declared ? declared->unit : std::string{});
  v.display_unit = text(*typed, "displayUnit", declared ? declared->display_unit : std::string{});
  v.relative_quantity = boolean(*typed, "relativeQuantity", declared && declared->relative_quantity);
  v.unbounded = boolean(*typed, "unbounded", declared && declared->unbounded);
  v.min = real(*typed, "min");
  v.max = real(*typed, "max");
  v.nominal = real(*typed, "nominal");
  if (declared) {
    if (!v.min) v.min = declared->min;
    if (!v.max) v.max = declared->max;
    if (!v.nominal) v.nominal = declared->nominal;
  }
  if (const auto d = unsigned_integer(*typed, "derivative")) {
    if (v.type != VariableType::Real) fail(*typed, where + ": only a Real can have a derivative attribute");
    if (*d == 0) fail(*typed, where + ": derivative=\"0\" (indices start at 1)");
    v.derivative = static_cast<std::size_t>(*d - 1);
  }
  v.reinit = boolean(*typed, "reinit", false);
  if (const char* start = typed->Attribute("start")) {
    v.start = parse_value(v.type, start);
    if (!v.start) {
      fail(*typed, where + ": start=" + in_quotes(start) + " is not a valid " + std::string(to_string(v.type)));
    }
  }
  // FMI 2.0 section 2.2.7: min <= start <= max. An FMU that breaks it would be refused its own
  // start value by every --set check, so it is refused here, naming the bound.
  if (v.min && v.max && *v.min > *v.max) {
    fail(*typed, where + ": min " + to_text(*v.min) + " is above max " + to_text(*v.max));
  }
  const std::optional<double> numeric_start =
      !v.start                                    ? std::nullopt
      : std::holds_alternative<double>(*v.start)  ? std::optional<double>(std::get<double>(*v.start))
      : std::holds_alternative<std::int32_t>(*v.start) ? std::optional<double>(std::get<std::int32_t>(*v.start))
                                                       : std::nullopt;
  if (numeric_start && ((v.min && *numeric_start < *v.min) || (v.max && *numeric_start > *v.max))) {
    fail(*typed, where + ": start " + to_text(*numeric_start) + " is outside its own range " +
                     (v.min ? to_text(*v.min) : std::string("-inf")) + " .. " + (v.max ? to_text(*v.max) : std::string("inf")));
  }
  if (!v.unit.empty()) {
    const auto unit = std::find_if(model.units.begin(), model.units.end(),
                                   [&](const Unit& u) { return u.name == v.unit; });
    if (unit == model.units.end()) {
      fail(*typed, where + ": unit " + in_quotes(v.unit) + " is not defined in UnitDefinitions");
    }
    if (!v.display_unit.empty() &&
        std::none_of(unit->display_units.begin(), unit->display_units.end(),
                     [&](const DisplayUnit& d) { return d.name == v.display_unit; })) {
      fail(*typed, where + ": displayUnit " + in_quotes(v.display_unit) + " is not a DisplayUnit of " + in_quotes(v.unit));
    }
  }
  check_variable(v);
  return v;
}

// The rules of FMI 2.0.5 section 2.2.7 that the XSD cannot express.
void Parser::check_variable(const ScalarVariable& v) const {
  const std::string where = "variable " + in_quotes(v.name);
  const auto c = v.causality;
  const auto var = v.variability;
  const bool valid_combination = [&] {
    switch (var) {
      case Variability::Constant:
        return c == Causality::Output || c == Causality::Local;
      case Variability::Fixed:
      case Variability::Tunable:
        return c == Causality::Parameter || c == Causality::CalculatedParameter || c == Causality::Local;
      case Variability::Discrete:
        return c == Causality::Input || c == Causality::Output || c == Causality::Local;
      case Variability::Continuous:
        return c == Causality::Input || c == Causality::Output || c == Causality::Local ||
               c == Causality::Independent;
    }
    return false;
  }();
  if (!valid_combination) {
    fail(v.line, where + ": causality=" + in_quotes(to_string(c)) + " with variability=" +
                     in_quotes(to_string(var)) + " is not allowed in FMI 2.0");
  }
  if (var == Variability::Continuous && v.type != VariableType::Real) {
    fail(v.line, where + ": only Real variables can be continuous");
  }
  if (c == Causality::Independent && v.type != VariableType::Real) {
    fail(v.line, where + ": the independent variable must be a Real");
  }
  if (v.initial) {
    const auto i = *v.initial;
    bool allowed = false;
    if (c == Causality::Input || c == Causality::Independent) {
      allowed = false;
    } else if (var == Variability::Constant || c == Causality::Parameter) {
      allowed = i == Initial::Exact;
    } else if (var == Variability::Fixed || var == Variability::Tunable) {
      allowed = i != Initial::Exact;  // calculatedParameter, local parameter-like
    } else {
      allowed = true;  // output/local, discrete/continuous
    }
    if (!allowed) {
      fail(v.line, where + ": initial=" + in_quotes(to_string(i)) + " is not allowed for causality=" +
                       in_quotes(to_string(c)) + ", variability=" + in_quotes(to_string(var)));
    }
  }
  const auto initial = v.effective_initial();
  const bool needs_start = c == Causality::Input ||
                           (initial && (*initial == Initial::Exact || *initial == Initial::Approx));
  const bool forbids_start = c == Causality::Independent || (initial && *initial == Initial::Calculated);
  if (needs_start && !v.start) {
    fail(v.line, where + " needs a start value (causality=" + in_quotes(to_string(c)) +
                     (initial ? ", initial=" + in_quotes(to_string(*initial)) : std::string{}) + ")");
  }
  if (forbids_start && v.start) {
    fail(v.line, where + " must not have a start value (" +
                     (c == Causality::Independent ? std::string("independent variable")
                                                  : "initial=\"calculated\"") + ")");
  }
}

// Variables of one base type sharing a value reference are aliases (legal in FMI 2.0, common in
// tool-generated FMUs); they are refused only when more than one of them could be set, because
// then the value the FMU sees depends on the order of the Set calls.
void Parser::check_value_references(const ModelDescription& model) const {
  auto base_type = [](VariableType t) {
    return t == VariableType::Enumeration ? VariableType::Integer : t;
  };
  auto settable = [](const ScalarVariable& v) {
    if (v.causality == Causality::Input) return true;
    if (v.variability == Variability::Constant) return false;
    const auto initial = v.effective_initial();
    return initial && (*initial == Initial::Exact || *initial == Initial::Approx);
  };
  std::map<std::pair<VariableType, ValueReference>, std::size_t> settable_by_reference;
  for (std::size_t i = 0; i < model.variables.size(); ++i) {
    const auto& v = model.variables[i];
    if (!settable(v)) continue;
    const auto key = std::make_pair(base_type(v.type), v.value_reference);
    const auto [it, inserted] = settable_by_reference.emplace(key, i);
    if (!inserted) {
      const auto& other = model.variables[it->second];
      fail(v.line, "duplicate value reference " + std::to_string(v.value_reference) + " of type " +
                       std::string(to_string(base_type(v.type))) + ": variables " +
                       in_quotes(other.name) + " (line " + std::to_string(other.line) + ") and " +
                       in_quotes(v.name) + " can both be set (aliases may share a value reference "
                       "only when at most one of them is settable)");
    }
  }
}

std::vector<Unknown> Parser::parse_unknowns(const XMLElement& list, std::size_t variable_count) const {
  std::vector<Unknown> unknowns;
  const std::string section = std::string("ModelStructure/") + list.Name();
  for (const XMLElement* u = list.FirstChildElement("Unknown"); u; u = u->NextSiblingElement("Unknown")) {
    Unknown unknown;
    unknown.line = u->GetLineNum();
    const auto index = unsigned_integer(*u, "index");
    if (!index) fail(*u, section + ": <Unknown> lacks the required attribute index");
    if (*index < 1 || *index > variable_count) {
      fail(*u, section + ": index " + std::to_string(*index) + " is not a variable (1.." +
                   std::to_string(variable_count) + ")");
    }
    unknown.variable = static_cast<std::size_t>(*index - 1);
    if (const char* deps = u->Attribute("dependencies")) {
      std::vector<std::size_t> indices;
      std::istringstream words{std::string(deps)};
      std::string word;
      while (words >> word) {
        std::uint64_t d = 0;
        const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), d);
        if (error != std::errc{} || end != word.data() + word.size() || d < 1 || d > variable_count) {
          fail(*u, section + ": dependency " + in_quotes(word) + " is not a variable index (1.." +
                       std::to_string(variable_count) + ")");
        }
        indices.push_back(static_cast<std::size_t>(d - 1));
      }
      unknown.dependencies = std::move(indices);
    }
    if (const char* kinds = u->Attribute("dependenciesKind")) {
      std::istringstream words{std::string(kinds)};
      std::string word;
      while (words >> word) {
        DependencyKind kind{};
        if (word == "dependent") kind = DependencyKind::Dependent;
        else if (word == "constant") kind = DependencyKind::Constant;
        else if (word == "fixed") kind = DependencyKind::Fixed;
        else if (word == "tunable") kind = DependencyKind::Tunable;
        else if (word == "discrete") kind = DependencyKind::Discrete;
        else fail(*u, section + ": unknown dependency kind " + in_quotes(word));
        unknown.dependency_kinds.push_back(kind);
      }
      if (!unknown.dependencies || unknown.dependencies->size() != unknown.dependency_kinds.size()) {
        fail(*u, section + ": dependenciesKind must have one entry per dependency");
      }
    }
    if (!unknowns.empty() && unknown.variable <= unknowns.back().variable) {
      fail(*u, section + " must list each variable once, ordered by index (" +
                   std::to_string(unknown.variable + 1) + " after " +
                   std::to_string(unknowns.back().variable + 1) + ")");
    }
    unknowns.push_back(std::move(unknown));
  }
  return unknowns;
}

// Complete and consistent, as importers require (docs/MODEL.md §6): every output listed in
// Outputs, every derivative in Derivatives refers to a state, and everything that is computed
// during initialization listed in InitialUnknowns.
void Parser::check_model_structure(const ModelDescription& model, const XMLElement& structure) const {
  const auto& ms = model.model_structure;
  const auto& vars = model.variables;
  std::vector<bool> in_outputs(vars.size(), false);
  for (const auto& u : ms.outputs) {
    if (vars[u.variable].causality != Causality::Output) {
      fail(u.line, "ModelStructure/Outputs lists " + in_quotes(vars[u.variable].name) +
                       ", which is not an output (causality=" + in_quotes(to_string(vars[u.variable].causality)) + ")");
    }
    in_outputs[u.variable] = true;
  }
  for (std::size_t i = 0; i < vars.size(); ++i) {
    if (vars[i].causality == Causality::Output && !in_outputs[i]) {
      fail(structure, "ModelStructure/Outputs lacks the output " + in_quotes(vars[i].name) +
                          " (line " + std::to_string(vars[i].line) + ")");
    }
  }
  std::vector<bool> must_be_initial_unknown(vars.size(), false);
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const auto initial = vars[i].effective_initial();
    const bool computed = initial && *initial != Initial::Exact;
    if ((vars[i].causality == Causality::Output && computed) ||
        vars[i].causality == Causality::CalculatedParameter) {
      must_be_initial_unknown[i] = true;
    }
  }
  for (const auto& u : ms.derivatives) {
    const auto& d = vars[u.variable];
    if (!d.derivative) {
      fail(u.line, "ModelStructure/Derivatives lists " + in_quotes(d.name) + ", which has no derivative attribute");
    }
    for (const std::size_t i : {u.variable, *d.derivative}) {
      const auto initial = vars[i].effective_initial();
      if (initial && *initial != Initial::Exact) must_be_initial_unknown[i] = true;
    }
  }
  std::vector<bool> in_initial(vars.size(), false);
  for (const auto& u : ms.initial_unknowns) in_initial[u.variable] = true;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    if (must_be_initial_unknown[i] && !in_initial[i]) {
      fail(structure, "ModelStructure/InitialUnknowns lacks " + in_quotes(vars[i].name) + " (line " +
                          std::to_string(vars[i].line) + "), which is computed during initialization");
    }
  }
}

ModelDescription Parser::parse(std::string_view xml) {
  // tinyxml2 expands no custom entities, but a DOCTYPE (and the entity declarations it carries)
  // has no place in a modelDescription.xml and is the vehicle of XML entity attacks: refuse it.
  for (const std::string_view marker : {std::string_view("<!DOCTYPE"), std::string_view("<!ENTITY")}) {
    if (const auto at = xml.find(marker); at != std::string_view::npos) {
      fail(line_of(xml, at), std::string(marker.substr(2)) + " declarations are not allowed in a modelDescription.xml");
    }
  }
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    fail(document.ErrorLineNum(), std::string("malformed XML: ") + document.ErrorName());
  }
  const XMLElement* root = document.RootElement();
  if (root == nullptr) fail(0, "malformed XML: no root element");
  if (std::string_view(root->Name()) != "fmiModelDescription") {
    fail(*root, "the root element is <" + std::string(root->Name()) + ">, not <fmiModelDescription>");
  }
  ModelDescription model;
  model.fmi_version = required(*root, "fmiVersion");
  if (model.fmi_version != "2.0") {
    const std::string_view major = std::string_view(model.fmi_version).substr(0, 2);
    const std::string standard = major == "1." ? "FMI 1.0 is" : major == "3." ? "FMI 3.0 is" : "this version is";
    fail(*root, "fmiVersion=" + in_quotes(model.fmi_version) + ": " + standard +
                    " not supported (dualcap imports FMI 2.0 co-simulation FMUs)");
  }
  model.model_name = required(*root, "modelName");
  model.guid = required(*root, "guid");
  model.description = text(*root, "description");
  model.author = text(*root, "author");
  model.version = text(*root, "version");
  model.copyright = text(*root, "copyright");
  model.license = text(*root, "license");
  model.generation_tool = text(*root, "generationTool");
  model.generation_date_and_time = text(*root, "generationDateAndTime");
  model.variable_naming_convention = text(*root, "variableNamingConvention", "flat");
  model.number_of_event_indicators =
      static_cast<std::size_t>(unsigned_integer(*root, "numberOfEventIndicators").value_or(0));

  if (const XMLElement* me = root->FirstChildElement("ModelExchange")) {
    model.model_exchange_identifier = required(*me, "modelIdentifier");
  }
  if (const XMLElement* cs = root->FirstChildElement("CoSimulation")) {
    model.co_simulation = parse_co_simulation(*cs);
  } else {
    fail(*root, std::string("no <CoSimulation> element: the FMU does not support co-simulation") +
                    (model.model_exchange_identifier ? " (it is Model Exchange only)" : ""));
  }
  if (const XMLElement* units = root->FirstChildElement("UnitDefinitions")) parse_units(*units, model);
  if (const XMLElement* types = root->FirstChildElement("TypeDefinitions")) parse_types(*types, model);
  if (const XMLElement* logs = root->FirstChildElement("LogCategories")) {
    for (const XMLElement* c = logs->FirstChildElement("Category"); c; c = c->NextSiblingElement("Category")) {
      model.log_categories.push_back({required(*c, "name"), text(*c, "description")});
    }
  }
  if (const XMLElement* de = root->FirstChildElement("DefaultExperiment")) parse_default_experiment(*de, model);

  const XMLElement* variables = root->FirstChildElement("ModelVariables");
  if (variables == nullptr) fail(*root, "no <ModelVariables> element");
  for (const XMLElement* v = variables->FirstChildElement("ScalarVariable"); v;
       v = v->NextSiblingElement("ScalarVariable")) {
    model.variables.push_back(parse_variable(*v, model));
    const auto& added = model.variables.back();
    const auto [it, inserted] = model.index_by_name.emplace(added.name, model.variables.size() - 1);
    if (!inserted) {
      fail(added.line, "duplicate variable name " + in_quotes(added.name) + " (first on line " +
                           std::to_string(model.variables[it->second].line) + ")");
    }
  }
  for (const auto& v : model.variables) {
    if (v.derivative && *v.derivative >= model.variables.size()) {
      fail(v.line, "variable " + in_quotes(v.name) + ": derivative=\"" + std::to_string(*v.derivative + 1) +
                       "\" is not a variable index");
    }
    if (v.derivative && model.variables[*v.derivative].type != VariableType::Real) {
      fail(v.line, "variable " + in_quotes(v.name) + " is the derivative of a non-Real variable");
    }
  }
  check_value_references(model);

  const XMLElement* structure = root->FirstChildElement("ModelStructure");
  if (structure == nullptr) fail(*root, "no <ModelStructure> element");
  const std::size_t n = model.variables.size();
  if (const XMLElement* e = structure->FirstChildElement("Outputs")) model.model_structure.outputs = parse_unknowns(*e, n);
  if (const XMLElement* e = structure->FirstChildElement("Derivatives")) model.model_structure.derivatives = parse_unknowns(*e, n);
  if (const XMLElement* e = structure->FirstChildElement("InitialUnknowns")) model.model_structure.initial_unknowns = parse_unknowns(*e, n);
  check_model_structure(model, *structure);
  return model;
}

}  // namespace

ModelDescription parse_model_description(std::string_view xml, std::string_view source) {
  return Parser(source).parse(xml);
}

ModelDescription read_model_description(const std::filesystem::path& file, std::string_view source) {
  const std::string label = source.empty() ? file.string() : std::string(source);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError(label + ": cannot read the file");
  std::ostringstream content;
  content << in.rdbuf();
  return parse_model_description(content.str(), label);
}

}  // namespace dualcap::master::model
