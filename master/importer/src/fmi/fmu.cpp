#include "dualcap/master/fmi/fmu.hpp"

#include <string_view>
#include <utility>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/fmi/resource_uri.hpp"
#include "dualcap/master/model/parse_model_description.hpp"

namespace dualcap::master {
namespace {

// Both unpack and parse, so that members can be initialised in order from the directory.
model::ModelDescription unpack_and_describe(const std::filesystem::path& file,
                                            const std::filesystem::path& directory,
                                            const ArchiveLimits& limits) {
  extract_archive(file, directory, limits);
  const auto description = directory / "modelDescription.xml";
  if (!std::filesystem::is_regular_file(description)) {
    throw LoadError(file.string() + ": no modelDescription.xml at the root of the archive");
  }
  return model::read_model_description(description, file.string() + ": modelDescription.xml");
}

std::filesystem::path linux64_binary(const std::filesystem::path& file,
                                     const std::filesystem::path& directory,
                                     const model::ModelDescription& model) {
  const std::string relative = "binaries/linux64/" + model.co_simulation->model_identifier + ".so";
  const auto binary = directory / relative;
  if (std::filesystem::is_regular_file(binary)) return binary;
  std::string platforms;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory / "binaries", error)) {
    if (entry.is_directory()) platforms += (platforms.empty() ? "" : ", ") + entry.path().filename().string();
  }
  throw LoadError(file.string() + ": no binary for linux64 (" + relative + " is missing; " +
                  (platforms.empty() ? std::string("the archive has no binaries at all")
                                     : "the archive has binaries for: " + platforms) + ")");
}

// Throws LoadError without the FMU's name: resolve_functions puts it in front.
void check_platform(const Fmi2Functions& f) {
  const char* version = f.getVersion();
  if (version == nullptr || std::string_view(version) != "2.0") {
    throw LoadError(std::string("fmi2GetVersion() returns \"") + (version ? version : "(null)") + "\", not \"2.0\"");
  }
  const char* platform = f.getTypesPlatform();
  if (platform == nullptr || std::string_view(platform) != "default") {
    throw LoadError(std::string("fmi2GetTypesPlatform() returns \"") + (platform ? platform : "(null)") +
                    "\", not \"default\"");
  }
}

SharedLibrary open_library(const std::filesystem::path& file, const std::filesystem::path& binary) {
  try {
    return SharedLibrary(binary);
  } catch (const LoadError& e) {
    throw LoadError(file.string() + ": " + e.what());
  }
}

Fmi2Functions resolve_functions(const std::filesystem::path& file, const SharedLibrary& library) {
  try {
    auto functions = Fmi2Functions::resolve(library);
    check_platform(functions);
    return functions;
  } catch (const LoadError& e) {
    throw LoadError(file.string() + ": " + e.what());
  }
}

}  // namespace

std::shared_ptr<const Fmu> Fmu::load(const std::filesystem::path& file, LoadOptions options) {
  try {
    return std::make_shared<const Fmu>(Key{}, file, std::move(options));
  } catch (const LoadError&) {
    throw;
  } catch (const std::exception& e) {  // e.g. the temporary directory could not be made
    throw LoadError(file.string() + ": " + e.what());
  }
}

Fmu::Fmu(Key, const std::filesystem::path& file, LoadOptions options)
    : file_(file),
      logger_(std::move(options.logger)),
      directory_("dualcap-fmu-", options.temp_parent),
      model_(unpack_and_describe(file_, directory_.path(), options.limits)),
      library_(open_library(file_, linux64_binary(file_, directory_.path(), model_))),
      functions_(resolve_functions(file_, library_)),
      resource_uri_(file_uri(directory_.path() / "resources")) {}

}  // namespace dualcap::master
