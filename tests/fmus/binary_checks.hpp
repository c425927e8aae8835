// What the packaged binary exports and needs at run time, for any of our FMUs.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "checks.hpp"
#include "importer.hpp"

namespace dualcap::test {

inline void expect_only_fmi2_exports(const std::filesystem::path& so) {
  const auto symbols = exported_symbols(so);
  ASSERT_FALSE(symbols.empty()) << so;
  for (const auto& s : symbols) EXPECT_TRUE(s.starts_with("fmi2")) << "exports " << s;
  for (const auto& name : Fmi2Library::function_names()) {
    EXPECT_NE(std::find(symbols.begin(), symbols.end(), name), symbols.end()) << "missing " << name;
  }
}

// Only the C runtime: libc, libm, the dynamic loader (libstdc++ and libgcc are linked in),
// nothing from a build or source tree, no RPATH/RUNPATH but $ORIGIN.
inline void expect_only_system_libraries(const std::filesystem::path& so) {
  const std::set<std::string> allowed{"linux-vdso.so.1", "libc.so.6", "libm.so.6",
                                      "ld-linux-x86-64.so.2", "libstdc++.so.6", "libgcc_s.so.1"};
  const auto needed = needed_libraries(so);
  ASSERT_FALSE(needed.empty());
  for (const auto& lib : needed) EXPECT_TRUE(allowed.count(lib) == 1) << "needs " << lib;
  EXPECT_EQ(std::count(needed.begin(), needed.end(), "libstdc++.so.6"), 0) << "libstdc++ not static";
  for (const auto& path : ldd_paths(so)) {
    EXPECT_TRUE(path.starts_with("/lib") || path.starts_with("/usr/lib")) << path;
  }
  const std::string dyn = dynamic_section(so);
  for (const char* tag : {"(RPATH)", "(RUNPATH)"}) {
    const auto at = dyn.find(tag);
    if (at != std::string::npos) {
      const auto line_end = dyn.find('\n', at);
      EXPECT_NE(dyn.substr(at, line_end - at).find("$ORIGIN"), std::string::npos) << dyn;
    }
  }
}

}  // namespace dualcap::test
