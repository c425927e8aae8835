// The fuzzed entry points of the master's parsers, shared by the libFuzzer harnesses (fuzz_*.cpp,
// built with clang in the ASan tree by .ci/fuzz) and by the regression test that replays the seed
// corpus and every input that once crashed (tests/robustness, any compiler).
//
// Each function returns normally for any bytes: a refusal is the parser's documented exception
// (LoadError or std::invalid_argument) and is caught here; anything else — another exception, a
// broken invariant of what was accepted, or a sanitizer report — is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace dualcap::fuzz {

using Bytes = std::span<const std::uint8_t>;

void model_description(Bytes data);  // master/importer/src/model: modelDescription.xml
void input_csv(Bytes data);          // master/importer/src/input: --input table against the Feedthrough model
void start_value(Bytes data);        // master/importer/src/input: --set NAME=VALUE against the Feedthrough model
void system_structure(Bytes data);   // master/importer/src/ssp: SystemStructure.ssd (sources below ssd_base/)
void parameter_set(Bytes data);      // master/importer/src/ssp: .ssv

struct Harness {
  std::string_view name;  // also the corpus folder: tests/fuzz/corpus/<name>/
  void (*run)(Bytes);
};

inline constexpr Harness kHarnesses[] = {
    {"model_description", model_description}, {"input_csv", input_csv},
    {"start_value", start_value},             {"system_structure", system_structure},
    {"parameter_set", parameter_set},
};

}  // namespace dualcap::fuzz
