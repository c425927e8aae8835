#include "dualcap/master/fmi/fmi2_functions.hpp"

#include <string>
#include <vector>

#include "dualcap/master/errors.hpp"
#include "dualcap/master/fmi/shared_library.hpp"

namespace dualcap::master {
namespace {

template <typename Function>
void bind(const SharedLibrary& library, const char* name, Function*& slot,
          std::vector<std::string>& missing) {
  // POSIX guarantees that a data pointer from dlsym converts to a function pointer.
  slot = reinterpret_cast<Function*>(library.symbol(name));
  if (slot == nullptr) missing.emplace_back(name);
}

}  // namespace

Fmi2Functions Fmi2Functions::resolve(const SharedLibrary& library) {
  Fmi2Functions f;
  std::vector<std::string> missing;
  bind(library, "fmi2GetTypesPlatform", f.getTypesPlatform, missing);
  bind(library, "fmi2GetVersion", f.getVersion, missing);
  bind(library, "fmi2SetDebugLogging", f.setDebugLogging, missing);
  bind(library, "fmi2Instantiate", f.instantiate, missing);
  bind(library, "fmi2FreeInstance", f.freeInstance, missing);
  bind(library, "fmi2SetupExperiment", f.setupExperiment, missing);
  bind(library, "fmi2EnterInitializationMode", f.enterInitializationMode, missing);
  bind(library, "fmi2ExitInitializationMode", f.exitInitializationMode, missing);
  bind(library, "fmi2Terminate", f.terminate, missing);
  bind(library, "fmi2Reset", f.reset, missing);
  bind(library, "fmi2GetReal", f.getReal, missing);
  bind(library, "fmi2GetInteger", f.getInteger, missing);
  bind(library, "fmi2GetBoolean", f.getBoolean, missing);
  bind(library, "fmi2GetString", f.getString, missing);
  bind(library, "fmi2SetReal", f.setReal, missing);
  bind(library, "fmi2SetInteger", f.setInteger, missing);
  bind(library, "fmi2SetBoolean", f.setBoolean, missing);
  bind(library, "fmi2SetString", f.setString, missing);
  bind(library, "fmi2GetFMUstate", f.getFMUstate, missing);
  bind(library, "fmi2SetFMUstate", f.setFMUstate, missing);
  bind(library, "fmi2FreeFMUstate", f.freeFMUstate, missing);
  bind(library, "fmi2SerializedFMUstateSize", f.serializedFMUstateSize, missing);
  bind(library, "fmi2SerializeFMUstate", f.serializeFMUstate, missing);
  bind(library, "fmi2DeSerializeFMUstate", f.deSerializeFMUstate, missing);
  bind(library, "fmi2GetDirectionalDerivative", f.getDirectionalDerivative, missing);
  bind(library, "fmi2SetRealInputDerivatives", f.setRealInputDerivatives, missing);
  bind(library, "fmi2GetRealOutputDerivatives", f.getRealOutputDerivatives, missing);
  bind(library, "fmi2DoStep", f.doStep, missing);
  bind(library, "fmi2CancelStep", f.cancelStep, missing);
  bind(library, "fmi2GetStatus", f.getStatus, missing);
  bind(library, "fmi2GetRealStatus", f.getRealStatus, missing);
  bind(library, "fmi2GetIntegerStatus", f.getIntegerStatus, missing);
  bind(library, "fmi2GetBooleanStatus", f.getBooleanStatus, missing);
  bind(library, "fmi2GetStringStatus", f.getStringStatus, missing);
  if (!missing.empty()) {
    std::string list;
    for (const auto& name : missing) list += (list.empty() ? "" : ", ") + name;
    throw LoadError(library.path().string() + " does not export the FMI 2.0 function" +
                    (missing.size() > 1 ? "s " : " ") + list);
  }
  return f;
}

}  // namespace dualcap::master
