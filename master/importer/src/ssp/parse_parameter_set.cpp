// ssv:ParameterSet (SSP 1.0 chapter 6) -> ParameterSet.
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/model/value_text.hpp"
#include "dualcap/master/ssp/parse_system_structure.hpp"
#include "xml_reader.hpp"

namespace dualcap::master::ssp {

using tinyxml2::XMLElement;

std::vector<Unit> read_units(const XmlReader& reader, const XMLElement& units) {
  std::vector<Unit> result;
  for (const XMLElement* u = units.FirstChildElement(); u != nullptr; u = u->NextSiblingElement()) {
    if (!reader.is(*u, kSscNamespace, "Unit")) reader.unexpected(*u, XmlReader::tag(units));
    Unit unit;
    unit.name = reader.required(*u, "name");
    unit.line = u->GetLineNum();
    for (const auto& other : result) {
      if (other.name == unit.name) {
        reader.fail(*u, "unit " + model::in_quotes(unit.name) + " is defined twice (also at line " +
                            std::to_string(other.line) + ")");
      }
    }
    for (const XMLElement* b = u->FirstChildElement(); b != nullptr; b = b->NextSiblingElement()) {
      if (!reader.is(*b, kSscNamespace, "BaseUnit")) continue;  // ssc:Annotations
      auto& base = unit.base;
      base.kg = reader.integer(*b, "kg", 0);
      base.m = reader.integer(*b, "m", 0);
      base.s = reader.integer(*b, "s", 0);
      base.A = reader.integer(*b, "A", 0);
      base.K = reader.integer(*b, "K", 0);
      base.mol = reader.integer(*b, "mol", 0);
      base.cd = reader.integer(*b, "cd", 0);
      base.rad = reader.integer(*b, "rad", 0);
      base.factor = reader.real(*b, "factor").value_or(1.0);
      base.offset = reader.real(*b, "offset").value_or(0.0);
    }
    result.push_back(std::move(unit));
  }
  return result;
}

namespace {

ParameterValue read_parameter(const XmlReader& reader, const XMLElement& element) {
  ParameterValue parameter;
  parameter.name = reader.required(element, "name");
  parameter.line = element.GetLineNum();
  const XMLElement* typed = nullptr;
  for (const XMLElement* child = element.FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
    if (reader.is(*child, kSsvNamespace, "Annotations")) continue;
    if (typed != nullptr) reader.unexpected(*child, "ssv:Parameter (one value per parameter)");
    typed = child;
  }
  if (typed == nullptr) reader.fail(element, "parameter " + model::in_quotes(parameter.name) + " has no value");
  const auto type_name = reader.name(*typed);
  if (type_name.ns != kSsvNamespace) reader.unexpected(*typed, "ssv:Parameter");
  using model::VariableType;
  if (type_name.local == "Real") parameter.type = VariableType::Real;
  else if (type_name.local == "Integer") parameter.type = VariableType::Integer;
  else if (type_name.local == "Boolean") parameter.type = VariableType::Boolean;
  else if (type_name.local == "String") parameter.type = VariableType::String;
  else if (type_name.local == "Enumeration") parameter.type = VariableType::Enumeration;
  else if (type_name.local == "Binary") {
    reader.fail(*typed, "parameter " + model::in_quotes(parameter.name) + ": Binary parameters are not supported");
  } else {
    reader.unexpected(*typed, "ssv:Parameter");
  }
  parameter.value = reader.required(*typed, "value");
  parameter.unit = reader.text(*typed, "unit");
  return parameter;
}

}  // namespace

// Also used for the inline ssv:ParameterSet of an ssd:ParameterBinding (same reader, same file).
ParameterSet read_parameter_set_element(const XmlReader& reader, const XMLElement& root) {
  if (!reader.is(root, kSsvNamespace, "ParameterSet")) {
    reader.fail(root, XmlReader::tag(root) + " is not an ssv:ParameterSet (namespace " +
                          std::string(kSsvNamespace) + ")");
  }
  const std::string version = reader.required(root, "version");
  if (version != "1.0") {
    reader.fail(root, "ssv:ParameterSet version=" + model::in_quotes(version) + " is not supported (only SSP 1.0)");
  }
  ParameterSet set;
  set.name = reader.required(root, "name");
  set.source = reader.source();
  std::set<std::string, std::less<>> names;
  for (const XMLElement* child = root.FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
    const auto n = reader.name(*child);
    if (n.ns == kSsvNamespace && n.local == "Parameters") {
      for (const XMLElement* p = child->FirstChildElement(); p != nullptr; p = p->NextSiblingElement()) {
        if (!reader.is(*p, kSsvNamespace, "Parameter")) reader.unexpected(*p, "ssv:Parameters");
        ParameterValue parameter = read_parameter(reader, *p);
        if (!names.insert(parameter.name).second) {
          reader.fail(*p, "parameter " + model::in_quotes(parameter.name) + " is given twice in this set");
        }
        set.parameters.push_back(std::move(parameter));
      }
    } else if (n.ns == kSsvNamespace && n.local == "Units") {
      set.units = read_units(reader, *child);
    } else if (n.ns == kSsvNamespace && (n.local == "Enumerations" || n.local == "Annotations")) {
      continue;  // enumeration values are matched by item name against the FMU's own types
    } else {
      reader.unexpected(*child, "ssv:ParameterSet");
    }
  }
  for (const auto& parameter : set.parameters) {
    if (parameter.unit.empty()) continue;
    bool declared = false;
    for (const auto& unit : set.units) declared = declared || unit.name == parameter.unit;
    if (!declared) {
      reader.fail(parameter.line, "parameter " + model::in_quotes(parameter.name) + ": unit " +
                                      model::in_quotes(parameter.unit) + " is not defined in ssv:Units");
    }
  }
  return set;
}

ParameterSet parse_parameter_set(std::string_view xml, std::string_view source) {
  const XmlReader reader(source);
  tinyxml2::XMLDocument document;
  reader.parse(xml, document);
  return read_parameter_set_element(reader, *document.RootElement());
}

ParameterSet read_parameter_set(const std::filesystem::path& file, std::string_view source) {
  const std::string label = source.empty() ? file.string() : std::string(source);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError(label + ": cannot read the parameter set");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_parameter_set(text.str(), label);
}

}  // namespace dualcap::master::ssp
