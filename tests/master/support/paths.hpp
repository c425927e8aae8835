// Where the test FMUs and the dualcap executable are (set by tests/master/CMakeLists.txt).
#pragma once

#include <filesystem>

namespace dualcap::master::testing {

inline std::filesystem::path test_fmu(const char* name) { return std::filesystem::path(TEST_FMU_DIR) / name; }
inline std::filesystem::path test_fmu_source(const char* name) {
  return std::filesystem::path(TEST_FMU_SOURCE_DIR) / name;
}
inline const char* dualcap_executable() { return DUALCAP_EXE; }

}  // namespace dualcap::master::testing
