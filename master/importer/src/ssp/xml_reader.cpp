#include "xml_reader.hpp"

#include <algorithm>
#include <string>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/model/value_text.hpp"

namespace dualcap::master::ssp {

using tinyxml2::XMLElement;

void XmlReader::parse(std::string_view xml, tinyxml2::XMLDocument& document) const {
  // tinyxml2 expands no custom entities, but a DOCTYPE has no place in SSP files and is the
  // vehicle of entity attacks (as for modelDescription.xml).
  for (const std::string_view marker : {std::string_view("<!DOCTYPE"), std::string_view("<!ENTITY")}) {
    if (const auto at = xml.find(marker); at != std::string_view::npos) {
      const int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
      fail(line, std::string(marker.substr(2)) + " declarations are not allowed");
    }
  }
  if (document.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    fail(document.ErrorLineNum(), std::string("malformed XML: ") + document.ErrorName());
  }
  if (document.RootElement() == nullptr) fail(0, "malformed XML: no root element");
}

void XmlReader::fail(int line, const std::string& reason) const {
  std::string message = source_;
  if (line > 0) message += ":" + std::to_string(line);
  message += ": " + reason;
  throw LoadError(message);
}

QualifiedName XmlReader::name(const XMLElement& element) const {
  const std::string_view full = element.Name();
  const auto colon = full.find(':');
  const std::string_view prefix = colon == std::string_view::npos ? std::string_view{} : full.substr(0, colon);
  const std::string_view local = colon == std::string_view::npos ? full : full.substr(colon + 1);
  const std::string declaration = prefix.empty() ? std::string("xmlns") : "xmlns:" + std::string(prefix);
  for (const tinyxml2::XMLNode* node = &element; node != nullptr; node = node->Parent()) {
    const XMLElement* e = node->ToElement();
    if (e == nullptr) break;
    if (const char* uri = e->Attribute(declaration.c_str())) return {uri, local};
  }
  if (!prefix.empty()) fail(element, "<" + std::string(full) + ">: the namespace prefix \"" + std::string(prefix) + "\" is not declared");
  return {{}, local};
}

bool XmlReader::is(const XMLElement& element, std::string_view ns, std::string_view local) const {
  const auto n = name(element);
  return n.ns == ns && n.local == local;
}

std::string XmlReader::tag(const XMLElement& element) {
  std::string text = element.Name();  // appended, not "<" + std::string(...): GCC 12's -Wrestrict misfires on that
  text.insert(text.begin(), '<');
  text += '>';
  return text;
}

std::string XmlReader::required(const XMLElement& element, const char* attribute) const {
  const char* value = element.Attribute(attribute);
  if (value == nullptr) fail(element, tag(element) + " lacks the required attribute " + attribute);
  return value;
}

std::string XmlReader::text(const XMLElement& element, const char* attribute, std::string fallback) const {
  const char* value = element.Attribute(attribute);
  return value != nullptr ? std::string(value) : fallback;
}

std::optional<double> XmlReader::real(const XMLElement& element, const char* attribute) const {
  const char* value = element.Attribute(attribute);
  if (value == nullptr) return std::nullopt;
  const auto parsed = model::parse_real(value);
  if (!parsed) fail(element, tag(element) + ": " + attribute + "=" + model::in_quotes(value) + " is not a number");
  return parsed;
}

int XmlReader::integer(const XMLElement& element, const char* attribute, int fallback) const {
  const char* value = element.Attribute(attribute);
  if (value == nullptr) return fallback;
  const auto parsed = model::parse_integer(value);
  if (!parsed) fail(element, tag(element) + ": " + attribute + "=" + model::in_quotes(value) + " is not an integer");
  return *parsed;
}

void XmlReader::unexpected(const XMLElement& element, std::string_view where) const {
  fail(element, tag(element) + " is not expected in " + std::string(where));
}

}  // namespace dualcap::master::ssp
