// A system description as the user names it: a SystemStructure.ssd on disk (its sources
// relative to its folder), or an .ssp archive (SystemStructure.ssd at the root, resources/...)
// unpacked with the FMU archive code, the same safety checks, into a private temporary folder
// that lives as long as the package.
#pragma once

#include <filesystem>
#include <memory>

#include "dualcap/master/fmi/archive.hpp"
#include "dualcap/master/fmi/temp_dir.hpp"
#include "dualcap/master/ssp/system_structure.hpp"

namespace dualcap::master::ssp {

class SystemPackage {
 public:
  // By extension: .ssd or .ssp. Throws LoadError "<file>: <reason>" (or with the line of the
  // description); nothing is left on disk when it throws.
  [[nodiscard]] static SystemPackage open(const std::filesystem::path& file, const ArchiveLimits& limits = {},
                                          const std::filesystem::path& temp_parent = {});

  [[nodiscard]] const SystemStructure& structure() const noexcept { return structure_; }
  // The folder the sources are resolved in (the unpacked archive, or the .ssd's folder).
  [[nodiscard]] const std::filesystem::path& root() const noexcept { return structure_.directory; }

 private:
  SystemPackage() = default;
  std::unique_ptr<TempDir> unpacked_;  // .ssp only
  SystemStructure structure_;
};

}  // namespace dualcap::master::ssp
