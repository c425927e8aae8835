// A minimal FMI 2.0 Co-Simulation importer for the tests, written independently of master/:
// unzips an .fmu into a temporary directory with libzip, reads modelDescription.xml with
// tinyxml2, dlopen()s the binary with RTLD_LOCAL and resolves every fmi2 function by name.
#pragma once

#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "dualcap/fmi2/fmi2_types.h"

namespace dualcap::test {

// The communication step of the unit tests: the capture system's 1 ms.
inline constexpr double kStep = 1e-3;

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void unzip(const std::filesystem::path& archive, const std::filesystem::path& into);
std::vector<std::string> zip_entries(const std::filesystem::path& archive);

struct ScalarVariable {
  std::size_t index = 0;  // 1-based position in ModelVariables
  std::string name;
  fmi2ValueReference vr = 0;
  std::string type;  // Real, Integer, Boolean, String
  std::string causality = "local";
  std::string variability = "continuous";
  std::string initial;  // "" when absent
  std::string unit;
  std::string description;
  std::optional<std::string> start, min, max;
};

struct Unknown {
  std::size_t index = 0;
  std::optional<std::vector<std::size_t>> dependencies;  // nullopt: attribute absent
};

struct ModelDescription {
  std::string fmi_version, model_name, guid, model_identifier, naming_convention;
  std::map<std::string, std::string> cosimulation;  // capability attributes as written
  std::vector<std::string> units, log_categories;
  std::map<std::string, double> default_experiment;
  std::vector<ScalarVariable> variables;
  std::vector<Unknown> outputs, initial_unknowns;
  bool has_outputs_element = false, has_initial_unknowns_element = false;

  static ModelDescription parse(const std::filesystem::path& xml);
  const ScalarVariable& var(const std::string& name) const;  // throws if absent
  fmi2ValueReference vr(const std::string& name) const { return var(name).vr; }
  std::vector<const ScalarVariable*> with_causality(const std::string& causality) const;
};

// Every fmi2 Co-Simulation and common function, resolved from one shared object.
class Fmi2Library {
 public:
  explicit Fmi2Library(const std::filesystem::path& so);
  ~Fmi2Library();
  Fmi2Library(const Fmi2Library&) = delete;
  Fmi2Library& operator=(const Fmi2Library&) = delete;

  fmi2GetTypesPlatformTYPE* GetTypesPlatform;
  fmi2GetVersionTYPE* GetVersion;
  fmi2SetDebugLoggingTYPE* SetDebugLogging;
  fmi2InstantiateTYPE* Instantiate;
  fmi2FreeInstanceTYPE* FreeInstance;
  fmi2SetupExperimentTYPE* SetupExperiment;
  fmi2EnterInitializationModeTYPE* EnterInitializationMode;
  fmi2ExitInitializationModeTYPE* ExitInitializationMode;
  fmi2TerminateTYPE* Terminate;
  fmi2ResetTYPE* Reset;
  fmi2GetRealTYPE* GetReal;
  fmi2GetIntegerTYPE* GetInteger;
  fmi2GetBooleanTYPE* GetBoolean;
  fmi2GetStringTYPE* GetString;
  fmi2SetRealTYPE* SetReal;
  fmi2SetIntegerTYPE* SetInteger;
  fmi2SetBooleanTYPE* SetBoolean;
  fmi2SetStringTYPE* SetString;
  fmi2GetFMUstateTYPE* GetFMUstate;
  fmi2SetFMUstateTYPE* SetFMUstate;
  fmi2FreeFMUstateTYPE* FreeFMUstate;
  fmi2SerializedFMUstateSizeTYPE* SerializedFMUstateSize;
  fmi2SerializeFMUstateTYPE* SerializeFMUstate;
  fmi2DeSerializeFMUstateTYPE* DeSerializeFMUstate;
  fmi2GetDirectionalDerivativeTYPE* GetDirectionalDerivative;
  fmi2SetRealInputDerivativesTYPE* SetRealInputDerivatives;
  fmi2GetRealOutputDerivativesTYPE* GetRealOutputDerivatives;
  fmi2DoStepTYPE* DoStep;
  fmi2CancelStepTYPE* CancelStep;
  fmi2GetStatusTYPE* GetStatus;
  fmi2GetRealStatusTYPE* GetRealStatus;
  fmi2GetIntegerStatusTYPE* GetIntegerStatus;
  fmi2GetBooleanStatusTYPE* GetBooleanStatus;
  fmi2GetStringStatusTYPE* GetStringStatus;

  static const std::vector<std::string>& function_names();  // the 34 names resolved above

 private:
  void* handle_ = nullptr;
};

// An .fmu as an importer sees it: unpacked, described, loaded.
class LoadedFmu {
 public:
  explicit LoadedFmu(const std::filesystem::path& fmu);
  const ModelDescription& md() const { return md_; }
  const Fmi2Library& lib() const { return *lib_; }
  const std::filesystem::path& root() const { return dir_.path(); }
  std::filesystem::path binary() const;
  std::string resource_uri() const;  // file:// URI of resources/

 private:
  TempDir dir_;
  ModelDescription md_;
  std::unique_ptr<Fmi2Library> lib_;
};

struct LogRecord {
  std::string instance;
  fmi2Status status;
  std::string category;
  std::string format;   // what the FMU passed as the format argument
  std::string message;  // the rendered text
};

// Collects the logger calls of the instances it is attached to (thread safe).
class LogCapture {
 public:
  static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                     fmi2String category, fmi2String message, ...);
  std::vector<LogRecord> records() const;
  bool contains(const std::string& text) const;
  void clear();

 private:
  mutable std::mutex mutex_;
  std::vector<LogRecord> records_;
};

// One instance, freed on destruction; value access by variable name (test convenience).
class Slave {
 public:
  Slave(const LoadedFmu& fmu, const std::string& name, LogCapture* log = nullptr,
        bool logging_on = false, const char* guid = nullptr);
  ~Slave();
  Slave(const Slave&) = delete;
  Slave& operator=(const Slave&) = delete;

  fmi2Component component() const { return c_; }
  const Fmi2Library& lib() const { return fmu_.lib(); }
  const ModelDescription& md() const { return fmu_.md(); }

  fmi2Status setup(double start = 0.0, std::optional<double> stop = std::nullopt);
  fmi2Status enter_init();
  fmi2Status exit_init();
  void initialize(double start = 0.0);  // setup + enter + exit, all must return fmi2OK
  fmi2Status step(double t, double h);

  fmi2Status set(const std::string& name, double value);
  fmi2Status set_int(const std::string& name, int value);
  fmi2Status set_bool(const std::string& name, bool value);
  double real(const std::string& name) const;
  int integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  // All Real, Integer and Boolean outputs, in ModelVariables order, as doubles.
  std::vector<double> outputs() const;

 private:
  const LoadedFmu& fmu_;
  fmi2CallbackFunctions callbacks_;
  fmi2Component c_ = nullptr;
};

}  // namespace dualcap::test
