// Checks an importer (or a careful user) makes on an FMU, beyond what the XSD says.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "importer.hpp"

namespace dualcap::test {

// Problems with ModelStructure against the declared causalities (empty: none): every output
// listed once in Outputs, in index order; InitialUnknowns exactly the outputs with initial
// approx/calculated and the calculated parameters, in index order; dependencies only on
// knowns, ascending and unique.
std::vector<std::string> model_structure_problems(const ModelDescription& md);

// Problems with the variables: unique names and value references, structured names, legal
// causality/variability/initial combinations, start where required and only there, units
// declared, descriptions present.
std::vector<std::string> variable_problems(const ModelDescription& md);

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};
CommandResult run_command(const std::string& command);

std::vector<std::string> exported_symbols(const std::filesystem::path& so);  // nm -D --defined-only
std::vector<std::string> needed_libraries(const std::filesystem::path& so);  // ldd, names only
std::vector<std::string> ldd_paths(const std::filesystem::path& so);          // ldd, resolved paths
std::string dynamic_section(const std::filesystem::path& so);                  // readelf -d

}  // namespace dualcap::test
