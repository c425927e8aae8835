// SystemStructure.ssd (SSP 1.0 chapter 5) -> SystemStructure, in the subset dualcap runs.
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/fmi/archive.hpp"
#include "dualcap/master/model/value_text.hpp"
#include "dualcap/master/ssp/parse_system_structure.hpp"
#include "xml_reader.hpp"

namespace dualcap::master::ssp {

using model::in_quotes;
using tinyxml2::XMLElement;

std::string_view to_string(ConnectorKind kind) noexcept {
  switch (kind) {
    case ConnectorKind::Input: return "input";
    case ConnectorKind::Output: return "output";
    case ConnectorKind::Parameter: return "parameter";
    case ConnectorKind::CalculatedParameter: return "calculatedParameter";
    case ConnectorKind::InOut: return "inout";
  }
  return "?";
}

const Component* SystemStructure::find_component(std::string_view component) const {
  for (const auto& c : components) {
    if (c.name == component) return &c;
  }
  return nullptr;
}

std::vector<std::filesystem::path> SystemStructure::files() const {
  std::vector<std::filesystem::path> read;
  const auto add_sets = [&read](const std::vector<ParameterBinding>& bindings) {
    for (const ParameterBinding& b : bindings) {
      if (!b.file.empty()) read.push_back(b.file);
    }
  };
  for (const Component& c : components) {
    read.push_back(c.fmu);
    add_sets(c.bindings);
  }
  add_sets(bindings);
  return read;
}

const Unit* SystemStructure::find_unit(std::string_view unit) const {
  for (const auto& u : units) {
    if (u.name == unit) return &u;
  }
  return nullptr;
}

namespace {

constexpr std::string_view kFmuType = "application/x-fmu-sharedlibrary";
constexpr std::string_view kParameterSetType = "application/x-ssp-parameter-set";
constexpr std::string_view kCoSimulationAnnotation = "org.dualcap.cosimulation";

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::optional<std::string> percent_decoded(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    if (i + 2 >= text.size() || hex_digit(text[i + 1]) < 0 || hex_digit(text[i + 2]) < 0) return std::nullopt;
    out += static_cast<char>(hex_digit(text[i + 1]) * 16 + hex_digit(text[i + 2]));
    i += 2;
  }
  return out;
}

class SsdParser {
 public:
  SsdParser(std::string_view source, const SourceBase& base) : reader_(source), base_(base) {}

  SystemStructure parse(std::string_view xml);

 private:
  void parse_system(const XMLElement& system, SystemStructure& out);
  Component parse_component(const XMLElement& element, const SystemStructure& out);
  std::vector<Connector> parse_connectors(const XMLElement& connectors, std::string_view owner);
  std::vector<ParameterBinding> parse_bindings(const XMLElement& bindings);
  Connection parse_connection(const XMLElement& element);
  void parse_default_experiment(const XMLElement& element, SystemStructure& out);
  // A file named by a source attribute: the resolved path and the label for messages.
  std::pair<std::filesystem::path, std::string> resolve(const XMLElement& element, const std::string& source,
                                                        std::string_view what);
  void check_units(const SystemStructure& out) const;

  XmlReader reader_;
  SourceBase base_;
};

SystemStructure SsdParser::parse(std::string_view xml) {
  tinyxml2::XMLDocument document;
  reader_.parse(xml, document);
  const XMLElement& root = *document.RootElement();
  if (!reader_.is(root, kSsdNamespace, "SystemStructureDescription")) {
    reader_.fail(root, "the root element " + XmlReader::tag(root) +
                           " is not an ssd:SystemStructureDescription (namespace " + std::string(kSsdNamespace) + ")");
  }
  const std::string version = reader_.required(root, "version");
  if (version != "1.0") {
    reader_.fail(root, "version=" + in_quotes(version) + " is not supported (dualcap reads SSP 1.0 descriptions)");
  }
  SystemStructure out;
  out.source = reader_.source();
  out.directory = base_.directory;
  out.name = reader_.required(root, "name");
  const XMLElement* system = nullptr;
  const XMLElement* default_experiment = nullptr;
  for (const XMLElement* child = root.FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
    const auto n = reader_.name(*child);
    if (n.ns == kSsdNamespace && n.local == "System") {
      if (system != nullptr) reader_.fail(*child, "a second ssd:System: a description has exactly one");
      system = child;
    } else if (n.ns == kSsdNamespace && n.local == "Units") {
      out.units = read_units(reader_, *child);
    } else if (n.ns == kSsdNamespace && n.local == "DefaultExperiment") {
      default_experiment = child;
    } else if (n.ns == kSsdNamespace && (n.local == "Enumerations" || n.local == "Annotations")) {
      continue;  // enumerations are matched by item name against the FMUs' own types
    } else {
      reader_.unexpected(*child, "ssd:SystemStructureDescription");
    }
  }
  if (system == nullptr) reader_.fail(root, "no ssd:System element");
  parse_system(*system, out);
  if (default_experiment != nullptr) parse_default_experiment(*default_experiment, out);
  check_units(out);
  return out;
}

void SsdParser::parse_system(const XMLElement& system, SystemStructure& out) {
  out.system_name = reader_.required(system, "name");
  for (const XMLElement* child = system.FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
    const auto n = reader_.name(*child);
    if (n.ns != kSsdNamespace) reader_.unexpected(*child, "ssd:System");
    if (n.local == "Connectors") {
      out.connectors = parse_connectors(*child, "the system");
    } else if (n.local == "ParameterBindings") {
      out.bindings = parse_bindings(*child);
    } else if (n.local == "Elements") {
      for (const XMLElement* e = child->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
        const auto en = reader_.name(*e);
        if (en.ns == kSsdNamespace && en.local == "Component") {
          out.components.push_back(parse_component(*e, out));
        } else if (en.ns == kSsdNamespace && en.local == "System") {
          reader_.fail(*e, "nested systems are not supported (ssd:System " + in_quotes(reader_.text(*e, "name")) +
                               " inside ssd:Elements): flatten the description into one system");
        } else if (en.ns == kSsdNamespace && en.local == "SignalDictionaryReference") {
          reader_.fail(*e, "signal dictionaries are not supported (ssd:SignalDictionaryReference)");
        } else {
          reader_.unexpected(*e, "ssd:Elements");
        }
      }
    } else if (n.local == "Connections") {
      for (const XMLElement* c = child->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
        if (!reader_.is(*c, kSsdNamespace, "Connection")) reader_.unexpected(*c, "ssd:Connections");
        out.connections.push_back(parse_connection(*c));
      }
    } else if (n.local == "SignalDictionaries") {
      reader_.fail(*child, "signal dictionaries are not supported (ssd:SignalDictionaries)");
    } else if (n.local == "ElementGeometry" || n.local == "SystemGeometry" || n.local == "GraphicalElements" ||
               n.local == "Annotations") {
      continue;  // presentation only
    } else {
      reader_.unexpected(*child, "ssd:System");
    }
  }
}

Component SsdParser::parse_component(const XMLElement& element, const SystemStructure& out) {
  Component component;
  component.name = reader_.required(element, "name");
  component.line = element.GetLineNum();
  if (component.name.empty() || component.name.find('.') != std::string::npos) {
    reader_.fail(element, "component name " + in_quotes(component.name) +
                              " must be non-empty and without '.': names of the form component.variable must be unambiguous");
  }
  if (const Component* other = out.find_component(component.name)) {
    reader_.fail(element, "component " + in_quotes(component.name) + " is declared twice (also at line " +
                              std::to_string(other->line) + ")");
  }
  const std::string type = reader_.text(element, "type", std::string(kFmuType));
  if (type != kFmuType) {
    reader_.fail(element, "component " + in_quotes(component.name) + ": type=" + in_quotes(type) +
                              " is not supported (only FMUs, " + std::string(kFmuType) + ")");
  }
  const std::string implementation = reader_.text(element, "implementation", "any");
  if (implementation != "any" && implementation != "CoSimulation") {
    reader_.fail(element, "component " + in_quotes(component.name) + ": implementation=" + in_quotes(implementation) +
                              " is not supported (dualcap runs FMUs as co-simulation)");
  }
  component.source = reader_.required(element, "source");
  component.fmu = resolve(element, component.source, "component " + in_quotes(component.name)).first;
  for (const XMLElement* child = element.FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
    const auto n = reader_.name(*child);
    if (n.ns != kSsdNamespace) reader_.unexpected(*child, "ssd:Component");
    if (n.local == "Connectors") {
      component.connectors = parse_connectors(*child, "component " + in_quotes(component.name));
    } else if (n.local == "ParameterBindings") {
      component.bindings = parse_bindings(*child);
    } else if (n.local != "ElementGeometry" && n.local != "Annotations") {
      reader_.unexpected(*child, "ssd:Component");
    }
  }
  return component;
}

std::vector<Connector> SsdParser::parse_connectors(const XMLElement& connectors, std::string_view owner) {
  std::vector<Connector> result;
  for (const XMLElement* c = connectors.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    if (!reader_.is(*c, kSsdNamespace, "Connector")) reader_.unexpected(*c, "ssd:Connectors");
    Connector connector;
    connector.name = reader_.required(*c, "name");
    connector.line = c->GetLineNum();
    for (const auto& other : result) {
      if (other.name == connector.name) {
        reader_.fail(*c, std::string(owner) + ": connector " + in_quotes(connector.name) +
                             " is declared twice (also at line " + std::to_string(other.line) + ")");
      }
    }
    const std::string kind = reader_.required(*c, "kind");
    if (kind == "input") connector.kind = ConnectorKind::Input;
    else if (kind == "output") connector.kind = ConnectorKind::Output;
    else if (kind == "parameter") connector.kind = ConnectorKind::Parameter;
    else if (kind == "calculatedParameter") connector.kind = ConnectorKind::CalculatedParameter;
    else if (kind == "inout") {
      reader_.fail(*c, std::string(owner) + ": connector " + in_quotes(connector.name) +
                           ": kind=\"inout\" is not supported (FMI 2.0 has no such causality)");
    } else {
      reader_.fail(*c, std::string(owner) + ": connector " + in_quotes(connector.name) + ": kind=" + in_quotes(kind) +
                           " is not input, output, parameter or calculatedParameter");
    }
    for (const XMLElement* t = c->FirstChildElement(); t != nullptr; t = t->NextSiblingElement()) {
      const auto n = reader_.name(*t);
      if (n.ns == kSsdNamespace && (n.local == "ConnectorGeometry" || n.local == "Annotations")) continue;
      if (n.ns != kSscNamespace) reader_.unexpected(*t, "ssd:Connector");
      using model::VariableType;
      if (n.local == "Real") {
        connector.type = VariableType::Real;
        connector.unit = reader_.text(*t, "unit");
      } else if (n.local == "Integer") connector.type = VariableType::Integer;
      else if (n.local == "Boolean") connector.type = VariableType::Boolean;
      else if (n.local == "String") connector.type = VariableType::String;
      else if (n.local == "Enumeration") connector.type = VariableType::Enumeration;
      else if (n.local == "Binary") {
        reader_.fail(*t, std::string(owner) + ": connector " + in_quotes(connector.name) +
                             ": Binary connectors are not supported (FMI 2.0 has no Binary type)");
      } else {
        reader_.unexpected(*t, "ssd:Connector");
      }
    }
    result.push_back(std::move(connector));
  }
  return result;
}

std::vector<ParameterBinding> SsdParser::parse_bindings(const XMLElement& bindings) {
  std::vector<ParameterBinding> result;
  for (const XMLElement* b = bindings.FirstChildElement(); b != nullptr; b = b->NextSiblingElement()) {
    if (!reader_.is(*b, kSsdNamespace, "ParameterBinding")) reader_.unexpected(*b, "ssd:ParameterBindings");
    ParameterBinding binding;
    binding.line = b->GetLineNum();
    binding.prefix = reader_.text(*b, "prefix");
    binding.source = reader_.text(*b, "source");
    const std::string type = reader_.text(*b, "type", std::string(kParameterSetType));
    if (type != kParameterSetType) {
      reader_.fail(*b, "ssd:ParameterBinding type=" + in_quotes(type) + " is not supported (only " +
                           std::string(kParameterSetType) + ", an .ssv parameter set)");
    }
    if (reader_.text(*b, "sourceBase", "SSD") != "SSD") {
      reader_.fail(*b, "ssd:ParameterBinding sourceBase=\"component\" is not supported (sources are relative to the .ssd)");
    }
    const XMLElement* inline_values = nullptr;
    for (const XMLElement* child = b->FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
      const auto n = reader_.name(*child);
      if (n.ns == kSsdNamespace && n.local == "ParameterValues") {
        inline_values = child;
      } else if (n.ns == kSsdNamespace && n.local == "ParameterMapping") {
        reader_.fail(*child, "parameter mappings are not supported (ssd:ParameterMapping): name the parameters "
                             "as the FMU variables are named");
      } else if (!(n.ns == kSsdNamespace && n.local == "Annotations")) {
        reader_.unexpected(*child, "ssd:ParameterBinding");
      }
    }
    if (inline_values != nullptr && !binding.source.empty()) {
      reader_.fail(*b, "ssd:ParameterBinding has both a source and inline ssd:ParameterValues");
    }
    if (inline_values != nullptr) {
      const XMLElement* set = inline_values->FirstChildElement();
      if (set == nullptr || set->NextSiblingElement() != nullptr) {
        reader_.fail(*inline_values, "ssd:ParameterValues must hold exactly one ssv:ParameterSet");
      }
      binding.values = read_parameter_set_element(reader_, *set);
    } else if (!binding.source.empty()) {
      const auto [file, label] = resolve(*b, binding.source, "ssd:ParameterBinding");
      binding.values = read_parameter_set(file, label);
      binding.file = file;
    } else {
      reader_.fail(*b, "ssd:ParameterBinding has neither a source nor inline ssd:ParameterValues");
    }
    result.push_back(std::move(binding));
  }
  return result;
}

Connection SsdParser::parse_connection(const XMLElement& element) {
  Connection connection;
  connection.line = element.GetLineNum();
  if (const char* e = element.Attribute("startElement")) connection.start.element = e;
  connection.start.connector = reader_.required(element, "startConnector");
  if (const char* e = element.Attribute("endElement")) connection.end.element = e;
  connection.end.connector = reader_.required(element, "endConnector");
  for (const XMLElement* child = element.FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
    const auto n = reader_.name(*child);
    if (n.ns == kSsdNamespace && (n.local == "ConnectionGeometry" || n.local == "Annotations")) continue;
    if (n.ns == kSscNamespace && n.local == "LinearTransformation") {
      const double factor = reader_.real(*child, "factor").value_or(1.0);
      const double offset = reader_.real(*child, "offset").value_or(0.0);
      if (factor != 1.0 || offset != 0.0) {
        reader_.fail(*child, "ssc:LinearTransformation factor=" + model::to_text(factor) + " offset=" +
                                 model::to_text(offset) + ": unit conversions and transformations are not supported "
                                 "(only the identity, factor 1 offset 0)");
      }
    } else if (n.ns == kSscNamespace && n.local.ends_with("MappingTransformation")) {
      reader_.fail(*child, XmlReader::tag(*child) + ": mapping transformations are not supported");
    } else {
      reader_.unexpected(*child, "ssd:Connection");
    }
  }
  return connection;
}

void SsdParser::parse_default_experiment(const XMLElement& element, SystemStructure& out) {
  out.start_time = reader_.real(element, "startTime");
  out.stop_time = reader_.real(element, "stopTime");
  for (const XMLElement* child = element.FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
    if (!reader_.is(*child, kSsdNamespace, "Annotations")) reader_.unexpected(*child, "ssd:DefaultExperiment");
    for (const XMLElement* a = child->FirstChildElement(); a != nullptr; a = a->NextSiblingElement()) {
      if (!reader_.is(*a, kSscNamespace, "Annotation")) reader_.unexpected(*a, "ssd:Annotations");
      if (reader_.required(*a, "type") != kCoSimulationAnnotation) continue;  // someone else's
      const XMLElement* hints = a->FirstChildElement();
      if (hints == nullptr) continue;
      if (const auto step = reader_.real(*hints, "stepSize")) {
        if (!(std::isfinite(*step) && *step > 0.0)) {
          reader_.fail(*hints, "stepSize=" + model::to_text(*step) + " must be finite and > 0");
        }
        out.hints.step_size = step;
      }
      if (const char* algorithm = hints->Attribute("algorithm")) {
        if (std::string_view(algorithm) != "gauss-seidel" && std::string_view(algorithm) != "jacobi") {
          reader_.fail(*hints, std::string("algorithm=") + in_quotes(algorithm) + " is not gauss-seidel or jacobi");
        }
        out.hints.algorithm = algorithm;
      }
    }
  }
}

std::pair<std::filesystem::path, std::string> SsdParser::resolve(const XMLElement& element, const std::string& source,
                                                                 std::string_view what) {
  const auto decoded = percent_decoded(source);
  if (!decoded) reader_.fail(element, std::string(what) + ": source=" + in_quotes(source) + " has a bad percent escape");
  std::string path = *decoded;
  const auto colon = path.find(':');
  const auto slash = path.find('/');
  const bool has_scheme = colon != std::string::npos && colon > 1 && (slash == std::string::npos || colon < slash);
  if (has_scheme) {
    if (!path.starts_with("file:")) {
      reader_.fail(element, std::string(what) + ": source=" + in_quotes(source) +
                                " is not supported (only relative paths and file: URIs)");
    }
    if (base_.confined) {
      reader_.fail(element, std::string(what) + ": source=" + in_quotes(source) +
                                " must be a relative path inside the .ssp archive");
    }
    path = path.substr(5);
    if (path.starts_with("//localhost/")) path = path.substr(11);
    else if (path.starts_with("///")) path = path.substr(2);
    if (path.empty() || path.front() != '/') {
      reader_.fail(element, std::string(what) + ": source=" + in_quotes(source) + " is not an absolute file: URI");
    }
  }
  std::filesystem::path file;
  std::string label;
  if (base_.confined) {
    if (const auto unsafe = unsafe_entry_name(path)) {
      reader_.fail(element, std::string(what) + ": source=" + in_quotes(source) + " " + *unsafe +
                                ": inside an .ssp only relative paths below the archive's root are allowed");
    }
  }
  if (!path.empty() && path.front() == '/') {
    file = path;
    label = path;
  } else {
    file = base_.directory / path;
    label = base_.label_prefix + path;
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    reader_.fail(element, std::string(what) + ": source " + in_quotes(source) + " does not exist (looked for " +
                              (base_.confined ? label : file.string()) + ")");
  }
  return {file, label};
}

void SsdParser::check_units(const SystemStructure& out) const {
  auto check = [&](const std::vector<Connector>& connectors) {
    for (const auto& c : connectors) {
      if (!c.unit.empty() && out.find_unit(c.unit) == nullptr) {
        reader_.fail(c.line, "connector " + in_quotes(c.name) + ": unit " + in_quotes(c.unit) +
                                 " is not defined in ssd:Units");
      }
    }
  };
  check(out.connectors);
  for (const auto& component : out.components) check(component.connectors);
}

}  // namespace

SystemStructure parse_system_structure(std::string_view xml, std::string_view source, const SourceBase& base) {
  return SsdParser(source, base).parse(xml);
}

SystemStructure read_system_structure(const std::filesystem::path& file, std::string_view source,
                                      const SourceBase& base) {
  const std::string label = source.empty() ? file.string() : std::string(source);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError(label + ": cannot read the system structure description");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_system_structure(text.str(), label, base);
}

}  // namespace dualcap::master::ssp
