// Where the FMI 2.0 / SSP 1.0 XML schemas are, for the tests that validate our XML against them.
// The schemas are not part of the repository: the environment variable DUALCAP_SCHEMA_DIR, or
// else the CMake cache variable of the same name (compiled in as DUALCAP_SCHEMA_DIR_DEFAULT),
// names a folder holding fmi2/fmi2ModelDescription.xsd and ssp1/*.xsd. Without one the schema
// tests skip (GTEST_SKIP, reported by CTest as skipped), never fail.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace dualcap::test {

#ifndef DUALCAP_SCHEMA_DIR_DEFAULT
#define DUALCAP_SCHEMA_DIR_DEFAULT ""
#endif

inline constexpr const char* kSchemaSkipMessage =
    "no XML schemas: set DUALCAP_SCHEMA_DIR (environment or CMake cache) to a folder with "
    "fmi2/ and ssp1/ to run this test";

// The schema file at `relative` under the schema folder, or nothing when no folder is given.
// A folder that is given but lacks the file is an error of the setup, reported by the caller.
inline std::optional<std::filesystem::path> schema_file(const std::string& relative) {
  const char* env = std::getenv("DUALCAP_SCHEMA_DIR");
  const std::string dir = env != nullptr && *env != '\0' ? env : DUALCAP_SCHEMA_DIR_DEFAULT;
  if (dir.empty()) return std::nullopt;
  return std::filesystem::path(dir) / relative;
}

}  // namespace dualcap::test
