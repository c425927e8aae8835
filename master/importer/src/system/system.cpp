// System::load: the .ssd checked against the FMUs it names.
#include "dualcap/master/system/system.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/input/setting_error.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master {

using model::Causality;
using model::in_quotes;
using model::VariableType;
using ssp::ConnectorKind;

namespace {

std::optional<model::BaseUnit> fmu_base_unit(const model::ModelDescription& model, std::string_view unit) {
  for (const auto& u : model.units) {
    if (u.name == unit) return u.base_unit;
  }
  return std::nullopt;
}

bool same_base(const std::optional<model::BaseUnit>& a, const std::optional<model::BaseUnit>& b) {
  if (!a || !b) return false;
  return a->kg == b->kg && a->m == b->m && a->s == b->s && a->A == b->A && a->K == b->K && a->mol == b->mol &&
         a->cd == b->cd && a->rad == b->rad && a->factor == b->factor && a->offset == b->offset;
}

model::Value default_value(VariableType type) {
  switch (type) {
    case VariableType::Real: return 0.0;
    case VariableType::Boolean: return false;
    case VariableType::String: return std::string();
    case VariableType::Integer:
    case VariableType::Enumeration: break;
  }
  return std::int32_t{0};
}

}  // namespace

class SystemLoader {
 public:
  SystemLoader(const ssp::SystemStructure& structure, const LoadOptions& options)
      : s_(structure), options_(options) {}

  System load() {
    system_.source_ = s_.source;
    system_.name_ = s_.system_name;
    system_.start_time_ = s_.start_time;
    system_.stop_time_ = s_.stop_time;
    system_.hints_ = s_.hints;
    load_components();
    for (std::size_t c = 0; c < s_.components.size(); ++c) check_connectors(c);
    make_system_connectors();
    for (const auto& connection : s_.connections) couple(connection);
    for (std::size_t c = 0; c < s_.components.size(); ++c) {
      for (const auto& binding : s_.components[c].bindings) bind(binding, c);
    }
    for (const auto& binding : s_.bindings) bind(binding, std::nullopt);  // the system's take precedence
    system_.order_ = derive_stepping_order(system_.components_, system_.couplings_, s_.source);
    report_undriven_inputs();
    return std::move(system_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& reason) const {
    throw LoadError(s_.source + ":" + std::to_string(line) + ": " + reason);
  }

  void load_components();
  void check_connectors(std::size_t c);
  void check_unit(int line, const std::string& what, const std::string& ssd_unit, const model::ModelDescription& model,
                  const std::string& fmu_unit) const;
  void make_system_connectors();
  std::optional<Port> endpoint(const ssp::Endpoint& e, int line, const ssp::Connector** connector) const;
  void couple(const ssp::Connection& connection);
  void bind(const ssp::ParameterBinding& binding, std::optional<std::size_t> component);
  void set_start(std::size_t c, StartValue value);
  void report_undriven_inputs() const;

  const ssp::SystemStructure& s_;
  const LoadOptions& options_;
  System system_;
};

void SystemLoader::load_components() {
  std::map<std::filesystem::path, std::shared_ptr<const Fmu>> loaded;
  for (const auto& component : s_.components) {
    std::error_code error;
    auto key = std::filesystem::weakly_canonical(component.fmu, error);
    if (error) key = component.fmu;
    auto& fmu = loaded[key];
    if (!fmu) {
      try {
        fmu = Fmu::load(component.fmu, options_);
      } catch (const LoadError& e) {
        fail(component.line, "component " + in_quotes(component.name) + " (source " + in_quotes(component.source) +
                                 "): " + e.what());
      }
    }
    SystemComponent unit;
    unit.name = component.name;
    unit.fmu = fmu;
    unit.line = component.line;
    unit.direct_feedthrough = has_direct_feedthrough(fmu->model());
    system_.components_.push_back(std::move(unit));
  }
}

void SystemLoader::check_unit(int line, const std::string& what, const std::string& ssd_unit,
                              const model::ModelDescription& model, const std::string& fmu_unit) const {
  if (ssd_unit.empty() || fmu_unit.empty() || ssd_unit == fmu_unit) return;
  model::BaseUnit ssd_base;
  if (const auto* u = s_.find_unit(ssd_unit)) ssd_base = u->base;
  if (same_base(ssd_base, fmu_base_unit(model, fmu_unit))) return;  // one unit under two names
  fail(line, what + ": the connector is in " + in_quotes(ssd_unit) + " but the FMU variable is in " + in_quotes(fmu_unit) +
                 " (unit conversions are not supported)");
}

void SystemLoader::check_connectors(std::size_t c) {
  const auto& component = s_.components[c];
  const auto& model = system_.components_[c].model();
  for (const auto& connector : component.connectors) {
    const std::string what = "connector " + in_quotes(connector.name) + " of component " + in_quotes(component.name);
    const auto* v = model.find(connector.name);
    if (v == nullptr) fail(connector.line, what + ": FMU " + in_quotes(model.model_name) + " has no such variable");
    const bool kind_matches = [&] {
      switch (connector.kind) {
        case ConnectorKind::Input: return v->causality == Causality::Input;
        case ConnectorKind::Output: return v->causality == Causality::Output;
        case ConnectorKind::Parameter: return v->causality == Causality::Parameter;
        case ConnectorKind::CalculatedParameter: return v->causality == Causality::CalculatedParameter;
        case ConnectorKind::InOut: return false;
      }
      return false;
    }();
    if (!kind_matches) {
      fail(connector.line, what + ": kind=" + in_quotes(ssp::to_string(connector.kind)) + " but the FMU variable has causality " +
                               in_quotes(model::to_string(v->causality)));
    }
    if (connector.type && *connector.type != v->type) {
      fail(connector.line, what + ": type mismatch: the connector is " + std::string(model::to_string(*connector.type)) +
                               ", the FMU variable is " + std::string(model::to_string(v->type)));
    }
    check_unit(connector.line, what, connector.unit, model, v->unit);
  }
}

void SystemLoader::make_system_connectors() {
  for (const auto& connector : s_.connectors) {
    if (connector.kind == ConnectorKind::CalculatedParameter) {
      fail(connector.line, "system connector " + in_quotes(connector.name) +
                               ": kind=\"calculatedParameter\" is not supported on the system itself");
    }
    SystemConnector out;
    out.name = connector.name;
    out.kind = connector.kind;
    out.type = connector.type.value_or(VariableType::Real);
    out.unit = connector.unit;
    out.value = default_value(out.type);
    out.line = connector.line;
    system_.connectors_.push_back(std::move(out));
  }
}

std::optional<Port> SystemLoader::endpoint(const ssp::Endpoint& e, int line, const ssp::Connector** connector) const {
  const std::vector<ssp::Connector>* list = &s_.connectors;
  std::size_t component = Port::kSystem;
  if (e.element) {
    const auto it = std::find_if(s_.components.begin(), s_.components.end(),
                                 [&](const ssp::Component& c) { return c.name == *e.element; });
    if (it == s_.components.end()) {
      fail(line, "ssd:Connection: unknown element " + in_quotes(*e.element) + " (no component of that name)");
    }
    component = static_cast<std::size_t>(it - s_.components.begin());
    list = &it->connectors;
  }
  const auto found = std::find_if(list->begin(), list->end(), [&](const ssp::Connector& c) { return c.name == e.connector; });
  if (found == list->end()) {
    fail(line, "ssd:Connection: " + (e.element ? "component " + in_quotes(*e.element) : std::string("the system")) +
                   " has no connector " + in_quotes(e.connector) + " (declare it in ssd:Connectors)");
  }
  *connector = &*found;
  if (component == Port::kSystem) return Port{Port::kSystem, static_cast<std::size_t>(found - list->begin())};
  return Port{component, *system_.components_[component].model().index_of(e.connector)};
}

void SystemLoader::couple(const ssp::Connection& connection) {
  const ssp::Connector* start_connector = nullptr;
  const ssp::Connector* end_connector = nullptr;
  const Port start = *endpoint(connection.start, connection.line, &start_connector);
  const Port end = *endpoint(connection.end, connection.line, &end_connector);
  const std::string text = system_.name_of(start) + " -> " + system_.name_of(end);
  // Which end is the source (SSP 1.0 section 5.3.6: by the kinds, not by start/end).
  auto is_source = [](const Port& p, ConnectorKind kind) {
    if (p.is_system()) return kind == ConnectorKind::Input || kind == ConnectorKind::Parameter;
    return kind == ConnectorKind::Output || kind == ConnectorKind::CalculatedParameter;
  };
  auto is_sink = [](const Port& p, ConnectorKind kind) {
    if (p.is_system()) return kind == ConnectorKind::Output;
    return kind == ConnectorKind::Input;
  };
  if (start.is_system() && end.is_system()) {
    fail(connection.line, "connection " + text + ": connections between two connectors of the system itself are not supported");
  }
  for (const auto* c : {start_connector, end_connector}) {
    if (c->kind == ConnectorKind::Parameter && !(c == start_connector ? start : end).is_system()) {
      fail(connection.line, "connection " + text + ": connections to parameters are not supported "
                                                   "(set parameters with ssd:ParameterBindings)");
    }
  }
  Coupling coupling;
  coupling.line = connection.line;
  if (is_source(start, start_connector->kind) && is_sink(end, end_connector->kind)) {
    coupling.from = start;
    coupling.to = end;
  } else if (is_source(end, end_connector->kind) && is_sink(start, start_connector->kind)) {
    coupling.from = end;
    coupling.to = start;
  } else {
    const bool both_sources = is_source(start, start_connector->kind) && is_source(end, end_connector->kind);
    fail(connection.line, "connection " + text + " connects " + (both_sources ? "an output to an output" : "an input to an input") +
                              " (" + std::string(ssp::to_string(start_connector->kind)) + " to " +
                              std::string(ssp::to_string(end_connector->kind)) + "): one end must produce the value, "
                              "the other consume it");
  }
  const auto from_type = system_.type_of(coupling.from);
  const auto to_type = system_.type_of(coupling.to);
  if (from_type != to_type) {
    fail(connection.line, "connection " + text + ": type mismatch: " + std::string(model::to_string(from_type)) + " to " +
                              std::string(model::to_string(to_type)));
  }
  if (from_type == VariableType::Enumeration && !coupling.from.is_system() && !coupling.to.is_system()) {
    const auto& a = system_.components_[coupling.from.component].model();
    const auto& b = system_.components_[coupling.to.component].model();
    const auto* ta = a.find_type(a.variables[coupling.from.index].declared_type);
    const auto* tb = b.find_type(b.variables[coupling.to.index].declared_type);
    const bool same = ta && tb && ta->items.size() == tb->items.size() &&
                      std::equal(ta->items.begin(), ta->items.end(), tb->items.begin(), [](const auto& x, const auto& y) {
                        return x.name == y.name && x.value == y.value;
                      });
    if (!same) fail(connection.line, "connection " + text + ": the two enumeration types have different items");
  }
  const std::string from_unit = system_.unit_of(coupling.from);
  const std::string to_unit = system_.unit_of(coupling.to);
  if (!from_unit.empty() && !to_unit.empty() && from_unit != to_unit) {
    auto base_of = [&](const Port& p, const std::string& unit) -> std::optional<model::BaseUnit> {
      if (p.is_system()) {
        const auto* u = s_.find_unit(unit);
        return u ? std::optional(u->base) : std::nullopt;
      }
      return fmu_base_unit(system_.components_[p.component].model(), unit);
    };
    if (!same_base(base_of(coupling.from, from_unit), base_of(coupling.to, to_unit))) {
      fail(connection.line, "connection " + text + ": unit mismatch: " + in_quotes(from_unit) + " to " + in_quotes(to_unit) +
                                " (unit conversions are not supported)");
    }
  }
  if (const auto other = system_.driver_of(coupling.to)) {
    fail(connection.line, "connection " + text + ": " + system_.name_of(coupling.to) +
                              " is already driven by the connection at line " +
                              std::to_string(system_.couplings_[*other].line) + " (an input takes one source)");
  }
  system_.couplings_.push_back(coupling);
}

void SystemLoader::set_start(std::size_t c, StartValue value) {
  auto& list = system_.components_[c].start_values;
  const auto it = std::find_if(list.begin(), list.end(), [&](const StartValue& s) { return s.variable == value.variable; });
  if (it != list.end()) {
    *it = std::move(value);
  } else {
    list.push_back(std::move(value));
  }
}

void SystemLoader::bind(const ssp::ParameterBinding& binding, std::optional<std::size_t> component) {
  const auto& set = binding.values;
  for (const auto& parameter : set.parameters) {
    const std::string full = binding.prefix + parameter.name;
    auto refuse = [&](const std::string& reason) -> void {
      throw LoadError(set.source + ":" + std::to_string(parameter.line) + ": parameter " + in_quotes(full) + ": " + reason);
    };
    std::optional<Port> port;
    if (component) {
      const auto index = system_.components_[*component].model().index_of(full);
      if (!index) refuse("component " + in_quotes(system_.components_[*component].name) + " has no such variable");
      port = Port{*component, *index};
    } else {
      port = system_.find(full);
      if (!port) {
        const auto dot = full.find('.');
        const std::string head = full.substr(0, dot);
        const bool known = std::any_of(system_.components_.begin(), system_.components_.end(),
                                       [&](const SystemComponent& c) { return c.name == head; });
        refuse(known ? "component " + in_quotes(head) + " has no variable " + in_quotes(full.substr(dot + 1))
                     : "no component or system connector of that name (names are component.variable)");
      }
    }
    const auto type = system_.type_of(*port);
    const bool type_matches = parameter.type == type ||
                              (parameter.type == VariableType::Integer && type == VariableType::Enumeration);
    if (!type_matches) {
      refuse("type mismatch: the parameter set gives " + std::string(model::to_string(parameter.type)) + ", " +
             system_.name_of(*port) + " is " + std::string(model::to_string(type)));
    }
    const std::string unit = system_.unit_of(*port);
    if (!parameter.unit.empty() && !unit.empty() && parameter.unit != unit) {
      std::optional<model::BaseUnit> given;
      for (const auto& u : set.units) {
        if (u.name == parameter.unit) given = u.base;
      }
      const auto wanted = port->is_system() ? std::optional<model::BaseUnit>{}
                                            : fmu_base_unit(system_.components_[port->component].model(), unit);
      if (!same_base(given, wanted)) {
        refuse("unit mismatch: the value is in " + in_quotes(parameter.unit) + ", " + system_.name_of(*port) + " in " +
               in_quotes(unit) + " (unit conversions are not supported)");
      }
    }
    if (const auto driver = system_.driver_of(*port)) {
      refuse("it is driven by the connection at line " + std::to_string(system_.couplings_[*driver].line) +
             " and takes its value from there");
    }
    if (port->is_system()) {
      auto& connector = system_.connectors_[port->index];
      if (connector.kind == ConnectorKind::Output) refuse("it is an output of the system");
      const auto value = model::parse_value(type, parameter.value);
      if (!value || (type == VariableType::Real && std::isnan(std::get<double>(*value)))) {
        refuse(in_quotes(parameter.value) + " is not a valid " + std::string(model::to_string(type)));
      }
      connector.value = *value;
      continue;
    }
    const auto& model = system_.components_[port->component].model();
    const auto& variable = model.variables[port->index];
    try {
      set_start(port->component, make_start_value(model, variable.name, parameter.value));
    } catch (const SettingError& e) {
      refuse(e.reason());
    }
  }
}

// A warning by default (a system may leave an input at its start value on purpose), a refusal
// under LoadOptions::strict.
void SystemLoader::report_undriven_inputs() const {
  const auto undriven = system_.undriven_inputs();
  if (undriven.empty()) return;
  std::string names;
  for (const Port& port : undriven) names += (names.empty() ? "" : ", ") + system_.name_of(port);
  const std::string text = s_.source + ": " + std::to_string(undriven.size()) + " input" + (undriven.size() == 1 ? "" : "s") +
                           " driven by no connection, keeping the start value for the whole run: " + names;
  if (options_.strict) throw LoadError(text + " (refused under --strict)");
  if (options_.logger.enabled(LogLevel::Warning)) options_.logger.log({LogLevel::Warning, {}, {}, text});
}

System System::load(const ssp::SystemStructure& structure, const LoadOptions& options) {
  return SystemLoader(structure, options).load();
}

std::optional<Port> System::find(std::string_view name) const {
  for (std::size_t i = 0; i < connectors_.size(); ++i) {
    if (connectors_[i].name == name) return Port{Port::kSystem, i};
  }
  const auto dot = name.find('.');
  if (dot == std::string_view::npos) return std::nullopt;
  for (std::size_t c = 0; c < components_.size(); ++c) {
    if (components_[c].name != name.substr(0, dot)) continue;
    if (const auto index = components_[c].model().index_of(name.substr(dot + 1))) return Port{c, *index};
    return std::nullopt;
  }
  return std::nullopt;
}

std::string System::name_of(const Port& port) const {
  if (port.is_system()) return connectors_[port.index].name;
  const auto& c = components_[port.component];
  return c.name + "." + c.model().variables[port.index].name;
}

model::VariableType System::type_of(const Port& port) const {
  if (port.is_system()) return connectors_[port.index].type;
  return components_[port.component].model().variables[port.index].type;
}

std::string System::unit_of(const Port& port) const {
  if (port.is_system()) return connectors_[port.index].unit;
  return components_[port.component].model().variables[port.index].unit;
}

std::vector<Port> System::undriven_inputs() const {
  std::vector<Port> undriven;
  for (std::size_t c = 0; c < components_.size(); ++c) {
    const auto& variables = components_[c].model().variables;
    for (std::size_t i = 0; i < variables.size(); ++i) {
      if (variables[i].causality != model::Causality::Input) continue;
      if (!driver_of(Port{c, i})) undriven.push_back(Port{c, i});
    }
  }
  return undriven;
}

std::optional<std::size_t> System::driver_of(const Port& port) const {
  for (std::size_t k = 0; k < couplings_.size(); ++k) {
    if (couplings_[k].to == port) return k;
  }
  return std::nullopt;
}

SystemStartValue parse_system_start_value(const System& system, std::string_view assignment) {
  const auto split = model::split_assignment(assignment);
  if (!split) throw SettingError(Setting::start_value, "", in_quotes(assignment) + " is not NAME=VALUE");
  const std::string name(split->name);
  const std::string_view text = split->value;
  const auto port = system.find(name);
  const auto refused = [&](const std::string& why) { return SettingError(Setting::start_value, name, why); };
  if (!port) {
    const auto dot = name.find('.');
    const std::string head = name.substr(0, std::min(dot, name.size()));
    for (const auto& c : system.components()) {
      if (c.name == head && dot != std::string::npos) {
        throw refused("component " + in_quotes(head) + " (model " + in_quotes(c.model().model_name) + ") has no variable " +
                      in_quotes(name.substr(dot + 1)));
      }
    }
    throw refused("no component or system connector " + in_quotes(head) + " (names on a system are component.variable)");
  }
  if (const auto driver = system.driver_of(*port)) {
    throw refused("the input is driven by " + system.name_of(system.couplings()[*driver].from) + " (connection at line " +
                  std::to_string(system.couplings()[*driver].line) + ") and takes its value from there");
  }
  if (port->is_system()) {
    const auto& connector = system.connectors()[port->index];
    if (connector.kind == ConnectorKind::Output) throw refused("it is an output of the system");
    const auto value = model::parse_value(connector.type, text);
    if (!value || (connector.type == VariableType::Real && std::isnan(std::get<double>(*value)))) {
      throw refused(in_quotes(text) + " is not a valid " + std::string(model::to_string(connector.type)));
    }
    return {*port, *value};
  }
  const auto& model = system.components()[port->component].model();
  const auto& variable = model.variables[port->index];
  try {
    return {*port, make_start_value(model, variable.name, text).value};
  } catch (const SettingError& e) {
    throw refused(e.reason());  // under the system's name, component.variable
  }
}

}  // namespace dualcap::master
