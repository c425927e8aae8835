// The GUID of a unit, derived from the content of its description: a canonical text of every
// declaration that modelDescription.xml is generated from (model info, capabilities, log
// categories, default experiment, variables with all attributes, model structure). The
// generator writes it into the XML; fmi2Instantiate computes it again from the same
// declarations and refuses any other GUID.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace dualcap::fmu {

class Model;

std::string canonical_description(const Model& model);
std::string model_guid(const Model& model);  // "{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}"

// FNV-1a, 64 bit: stable across compilers and platforms (std::hash is not).
std::uint64_t fnv1a64(std::string_view text, std::uint64_t basis = 0xcbf29ce484222325ULL);

// Shortest text that reads back to the same double ("0.1", "1e-08", "inf" never occurs here).
std::string format_real(double value);

}  // namespace dualcap::fmu
