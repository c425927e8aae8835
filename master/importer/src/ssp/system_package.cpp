#include "dualcap/master/ssp/system_package.hpp"

#include "dualcap/master/errors.hpp"
#include "dualcap/master/ssp/parse_system_structure.hpp"

namespace dualcap::master::ssp {

SystemPackage SystemPackage::open(const std::filesystem::path& file, const ArchiveLimits& limits,
                                  const std::filesystem::path& temp_parent) {
  SystemPackage package;
  const std::string label = file.string();
  const auto extension = file.extension();
  if (extension == ".ssd") {
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error)) throw LoadError(label + ": no such file");
    auto directory = file.parent_path();
    if (directory.empty()) directory = ".";
    package.structure_ = read_system_structure(file, label, SourceBase{directory, false, directory.string() + "/"});
    return package;
  }
  if (extension != ".ssp") {
    throw LoadError(label + ": not a system description (expected a .ssd file or an .ssp archive)");
  }
  try {
    package.unpacked_ = std::make_unique<TempDir>("dualcap-ssp-", temp_parent);
  } catch (const std::exception& e) {
    throw LoadError(label + ": " + e.what());
  }
  const auto& root = package.unpacked_->path();
  extract_archive(file, root, limits);
  const auto description = root / "SystemStructure.ssd";
  std::error_code error;
  if (!std::filesystem::is_regular_file(description, error)) {
    throw LoadError(label + ": no SystemStructure.ssd at the root of the archive");
  }
  package.structure_ = read_system_structure(description, label + ":SystemStructure.ssd",
                                             SourceBase{root, true, label + ":"});
  return package;
}

}  // namespace dualcap::master::ssp
