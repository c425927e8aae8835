// An FMI 2.0 co-simulation FMU, unpacked, described and loaded: the private temporary
// directory, the parsed modelDescription.xml, the dlopen'ed binary and its resolved functions.
// Instances (fmi/instance.hpp) share ownership, so the binary outlives every instance of it.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>

#include "dualcap/master/fmi/archive.hpp"
#include "dualcap/master/fmi/fmi2_functions.hpp"
#include "dualcap/master/fmi/log.hpp"
#include "dualcap/master/fmi/shared_library.hpp"
#include "dualcap/master/fmi/temp_dir.hpp"
#include "dualcap/master/model/model_description.hpp"

namespace dualcap::master {

struct LoadOptions {
  ArchiveLimits limits;
  std::filesystem::path temp_parent;  // where the private directory is made; empty: $TMPDIR or /tmp
  Logger logger;                      // inherited by the instances
  // A system: an input of a component that no connection drives (it keeps its start value for
  // the whole run) is refused (LoadError) instead of reported as a warning.
  bool strict = false;
};

class Fmu {
  struct Key {};  // construction only through load()

 public:
  // Unpacks `file` into a private temporary directory, parses and checks modelDescription.xml,
  // loads binaries/linux64/<modelIdentifier>.so and resolves every fmi2 function. Throws
  // LoadError "<file>: <reason>"; nothing is left on disk when it throws.
  [[nodiscard]] static std::shared_ptr<const Fmu> load(const std::filesystem::path& file,
                                                       LoadOptions options = {});

  Fmu(Key, const std::filesystem::path& file, LoadOptions options);
  Fmu(const Fmu&) = delete;
  Fmu& operator=(const Fmu&) = delete;

  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }
  [[nodiscard]] const model::ModelDescription& model() const noexcept { return model_; }
  [[nodiscard]] const model::CoSimulationCapabilities& co_simulation() const noexcept {
    return *model_.co_simulation;
  }
  [[nodiscard]] const Fmi2Functions& functions() const noexcept { return functions_; }
  [[nodiscard]] const std::filesystem::path& directory() const noexcept { return directory_.path(); }
  [[nodiscard]] const std::string& resource_uri() const noexcept { return resource_uri_; }
  [[nodiscard]] const Logger& logger() const noexcept { return logger_; }

 private:
  friend class Instance;
  // Live instances, for canBeInstantiatedOnlyOncePerProcess.
  [[nodiscard]] int acquire_instance_slot() const noexcept { return ++live_instances_; }
  void release_instance_slot() const noexcept { --live_instances_; }

  std::filesystem::path file_;
  Logger logger_;
  TempDir directory_;  // declared before the library: removed only after dlclose
  model::ModelDescription model_;
  SharedLibrary library_;
  Fmi2Functions functions_;
  std::string resource_uri_;
  mutable std::atomic<int> live_instances_{0};
};

}  // namespace dualcap::master
