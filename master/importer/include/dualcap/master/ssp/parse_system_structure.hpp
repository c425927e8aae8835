// SystemStructure.ssd / *.ssv -> SystemStructure / ParameterSet (tinyxml2, namespace-aware),
// refusing clearly, with file and line, everything outside the subset dualcap runs.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "dualcap/master/ssp/system_structure.hpp"

namespace dualcap::master::ssp {

// Where the files a description refers to (FMUs, .ssv) are looked for.
struct SourceBase {
  std::filesystem::path directory;  // relative sources are resolved against it
  // Inside an unpacked .ssp: only relative paths that stay below `directory` are accepted.
  bool confined = false;
  // How to name a file below `directory` in messages: "<label_prefix><relative path>".
  std::string label_prefix;
};

// Throws LoadError "<source>:<line>: <reason>" for malformed XML, a DOCTYPE, a root other than
// ssd:SystemStructureDescription version="1.0", nested systems, signal dictionaries, parameter
// mappings, transformations other than the identity, non-FMU or Model-Exchange-only
// components, inout or Binary connectors, duplicate names, component names with a '.', a
// source that is not a relative path (or, outside an archive, a file: URI) or does not exist,
// undeclared units, a bad value in our cosimulation annotation, and everything
// parse_parameter_set refuses in a bound .ssv. Checks against the FMUs come later (System).
[[nodiscard]] SystemStructure parse_system_structure(std::string_view xml, std::string_view source,
                                                     const SourceBase& base);
[[nodiscard]] SystemStructure read_system_structure(const std::filesystem::path& file, std::string_view source,
                                                    const SourceBase& base);

// An ssv:ParameterSet version="1.0" with Real/Integer/Boolean/String/Enumeration parameters;
// Binary and duplicate names are refused.
[[nodiscard]] ParameterSet parse_parameter_set(std::string_view xml, std::string_view source);
[[nodiscard]] ParameterSet read_parameter_set(const std::filesystem::path& file, std::string_view source = {});

}  // namespace dualcap::master::ssp
