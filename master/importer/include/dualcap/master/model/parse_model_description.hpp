// modelDescription.xml -> ModelDescription, refusing what the master cannot run safely or what
// the standard forbids even where the XSD lets it through.
#pragma once

#include <filesystem>
#include <string_view>

#include "dualcap/master/model/model_description.hpp"

namespace dualcap::master::model {

// Throws LoadError "<source>:<line>: <reason>" (line 0 when the reason has no line), e.g. for
// malformed XML, a DOCTYPE or entity declaration, fmiVersion other than "2.0", a missing
// CoSimulation element, duplicate names, value references shared by two settable variables,
// an unknown unit or type, an invalid causality/variability/initial combination, a missing or
// forbidden start value, or a ModelStructure that is incomplete, unordered or out of range.
[[nodiscard]] ModelDescription parse_model_description(std::string_view xml, std::string_view source);

// Reads the file and parses it; `source` labels messages (default: the path).
[[nodiscard]] ModelDescription read_model_description(const std::filesystem::path& file,
                                                      std::string_view source = {});

}  // namespace dualcap::master::model
