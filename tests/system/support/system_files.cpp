#include "support/system_files.hpp"

#include <string>

#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master::testing {

std::string ssd(std::string_view system, std::string_view tail) {
  std::string text =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<ssd:SystemStructureDescription version=\"1.0\" name=\"test\"\n"
      "    xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"\n"
      "    xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n"
      "    xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\">\n"
      "<ssd:System name=\"test\">\n";
  text += system;
  text += "</ssd:System>\n";
  text += tail;
  text += "</ssd:SystemStructureDescription>\n";
  return text;
}

std::string component(std::string_view name, std::string_view fmu, std::string_view children) {
  return "<ssd:Component name=\"" + std::string(name) + "\" source=\"resources/" + std::string(fmu) + ".fmu\">\n" +
         std::string(children) + "</ssd:Component>\n";
}

namespace {
std::string element_list(std::string_view tag, const std::vector<std::string>& list) {
  std::string text = "<ssd:" + std::string(tag) + ">\n";
  for (const auto& c : list) text += c;
  return text + "</ssd:" + std::string(tag) + ">\n";
}
}  // namespace

std::string connectors(const std::vector<std::string>& list) { return element_list("Connectors", list); }

std::string connections(const std::vector<std::string>& list) { return element_list("Connections", list); }

std::string ode_ports() { return connectors({connector("u", "input"), connector("x", "output")}); }

std::string connector(std::string_view name, std::string_view kind, std::string_view type, std::string_view unit) {
  std::string text = "<ssd:Connector name=\"" + std::string(name) + "\" kind=\"" + std::string(kind) + "\">";
  if (!type.empty()) {
    text += "<ssc:" + std::string(type);
    if (!unit.empty()) text += " unit=\"" + std::string(unit) + "\"";
    text += "/>";
  }
  return text + "</ssd:Connector>\n";
}

std::string connection(std::string_view from_element, std::string_view from, std::string_view to_element,
                       std::string_view to) {
  std::string text = "<ssd:Connection";
  if (!from_element.empty()) text += " startElement=\"" + std::string(from_element) + "\"";
  text += " startConnector=\"" + std::string(from) + "\"";
  if (!to_element.empty()) text += " endElement=\"" + std::string(to_element) + "\"";
  text += " endConnector=\"" + std::string(to) + "\"/>\n";
  return text;
}

namespace {

std::string reals(const std::vector<std::pair<std::string, double>>& parameters) {
  std::string text = "<ssv:Parameters>\n";
  for (const auto& [name, value] : parameters) {
    text += "<ssv:Parameter name=\"" + name + "\"><ssv:Real value=\"" + model::to_text(value) + "\"/></ssv:Parameter>\n";
  }
  return text + "</ssv:Parameters>\n";
}

}  // namespace

std::string inline_reals(const std::vector<std::pair<std::string, double>>& parameters, std::string_view prefix) {
  std::string text = "<ssd:ParameterBindings><ssd:ParameterBinding";
  if (!prefix.empty()) text += " prefix=\"" + std::string(prefix) + "\"";
  text += "><ssd:ParameterValues>\n<ssv:ParameterSet version=\"1.0\" name=\"inline\">\n";
  text += reals(parameters);
  return text + "</ssv:ParameterSet>\n</ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\n";
}

std::string parameter_set(const std::vector<std::pair<std::string, double>>& parameters) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<ssv:ParameterSet version=\"1.0\" name=\"set\" "
         "xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\">\n" +
         reals(parameters) + "</ssv:ParameterSet>\n";
}

SystemFolder::SystemFolder(const std::vector<std::string>& fmus, const std::string& tag) : dir_(tag) {
  std::filesystem::create_directories(dir_.path() / "resources");
  for (const auto& name : fmus) {
    const std::string file = name + ".fmu";
    std::filesystem::copy_file(test_fmu(file.c_str()), dir_.path() / "resources" / file);
  }
}

std::filesystem::path SystemFolder::write(const std::string& text, const std::string& name) const {
  const auto file = dir_.path() / name;
  write_text(file, text);
  return file;
}

}  // namespace dualcap::master::testing
