// What the .ssd and .ssv parsers share: namespace-aware element names on top of tinyxml2
// (which knows no namespaces), typed attributes, and refusals that name file and line.
#pragma once

#include <tinyxml2.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/master/ssp/system_structure.hpp"

namespace dualcap::master::ssp {

inline constexpr std::string_view kSsdNamespace = "http://ssp-standard.org/SSP1/SystemStructureDescription";
inline constexpr std::string_view kSscNamespace = "http://ssp-standard.org/SSP1/SystemStructureCommon";
inline constexpr std::string_view kSsvNamespace = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

struct QualifiedName {
  std::string_view ns;  // empty for an undeclared prefix (refused by XmlReader::name)
  std::string_view local;
};

class XmlReader {
 public:
  explicit XmlReader(std::string_view source) : source_(source) {}

  [[nodiscard]] const std::string& source() const noexcept { return source_; }

  // Parses `xml` into `document`, refusing DOCTYPE/ENTITY declarations and malformed XML.
  void parse(std::string_view xml, tinyxml2::XMLDocument& document) const;

  [[noreturn]] void fail(int line, const std::string& reason) const;
  [[noreturn]] void fail(const tinyxml2::XMLElement& element, const std::string& reason) const {
    fail(element.GetLineNum(), reason);
  }

  // The element's namespace (resolved through the xmlns declarations of it and its ancestors)
  // and local name; an undeclared prefix is refused.
  [[nodiscard]] QualifiedName name(const tinyxml2::XMLElement& element) const;
  [[nodiscard]] bool is(const tinyxml2::XMLElement& element, std::string_view ns, std::string_view local) const;
  // "ssd:Component" as written, for messages.
  [[nodiscard]] static std::string tag(const tinyxml2::XMLElement& element);

  [[nodiscard]] std::string required(const tinyxml2::XMLElement& element, const char* attribute) const;
  [[nodiscard]] std::string text(const tinyxml2::XMLElement& element, const char* attribute,
                                 std::string fallback = {}) const;
  [[nodiscard]] std::optional<double> real(const tinyxml2::XMLElement& element, const char* attribute) const;
  [[nodiscard]] int integer(const tinyxml2::XMLElement& element, const char* attribute, int fallback) const;

  // Refuses an element that is not in the expected place: "<ssd:X> is not supported here".
  [[noreturn]] void unexpected(const tinyxml2::XMLElement& element, std::string_view where) const;

 private:
  std::string source_;
};

// The ssc:Unit children of an ssd:Units or ssv:Units element; duplicate names are refused.
[[nodiscard]] std::vector<Unit> read_units(const XmlReader& reader, const tinyxml2::XMLElement& units);

// An ssv:ParameterSet element: the root of an .ssv, or inline in an ssd:ParameterValues.
[[nodiscard]] ParameterSet read_parameter_set_element(const XmlReader& reader, const tinyxml2::XMLElement& root);

}  // namespace dualcap::master::ssp
