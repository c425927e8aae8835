// The FMI 2.0 Co-Simulation entry points, implemented once for every unit. Each one turns the
// fmi2Component back into its Instance and runs the operation through Instance::guarded, which
// enforces the calling sequence and keeps exceptions on this side of the C boundary.
#include "dualcap/fmi2/fmi2_functions.h"

#include <memory>
#include <string>

#include "dualcap/fmu/fingerprint.hpp"
#include "dualcap/fmu/model.hpp"
#include "dualcap/fmu/resource_uri.hpp"
#include "instance.hpp"

using dualcap::fmu::Call;
using dualcap::fmu::Instance;

namespace {

Instance* as_instance(fmi2Component c) { return static_cast<Instance*>(c); }

template <class Op>
fmi2Status run(fmi2Component c, Call call, Op&& op) noexcept {
  if (c == nullptr) return fmi2Error;  // nobody to log to
  Instance& s = *as_instance(c);
  return s.guarded(call, [&] { return op(s); });
}

void log_without_instance(const fmi2CallbackFunctions* f, fmi2String name, const std::string& text) {
  if (f != nullptr && f->logger != nullptr) {
    f->logger(f->componentEnvironment, name != nullptr ? name : "", fmi2Error, "logStatusError",
              "%s", text.c_str());
  }
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
  return run(c, Call::SetDebugLogging, [&](Instance& s) {
    return s.set_debug_logging(loggingOn != fmi2False, nCategories, categories);
  });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn) {
  static_cast<void>(visible);  // no user interface to show
  try {
    if (functions == nullptr) return nullptr;
    if (instanceName == nullptr || instanceName[0] == '\0') {
      log_without_instance(functions, instanceName, "fmi2Instantiate: instanceName must not be empty");
      return nullptr;
    }
    if (fmuType != fmi2CoSimulation) {
      log_without_instance(functions, instanceName,
                           "fmi2Instantiate: this FMU implements Co-Simulation only (fmuType = " +
                               std::to_string(static_cast<int>(fmuType)) + ")");
      return nullptr;
    }
    auto model = dualcap::fmu::create_unit_model();
    model->check_declarations();
    std::string guid = dualcap::fmu::model_guid(*model);
    if (fmuGUID == nullptr || guid != fmuGUID) {
      log_without_instance(functions, instanceName,
                           "fmi2Instantiate: GUID " + std::string(fmuGUID ? fmuGUID : "(NULL)") +
                               " does not match this binary's " + guid +
                               " (modelDescription.xml and binary differ)");
      return nullptr;
    }
    std::string resources;
    bool bad_resources = false;
    if (fmuResourceLocation != nullptr && fmuResourceLocation[0] != '\0') {
      if (auto path = dualcap::fmu::file_uri_to_path(fmuResourceLocation)) {
        resources = std::move(*path);
      } else {
        bad_resources = true;  // we need no resources: say so, and carry on
      }
    }
    auto instance = std::make_unique<Instance>(instanceName, *functions, loggingOn != fmi2False,
                                               std::move(model), std::move(guid), std::move(resources));
    if (bad_resources && instance->enabled(dualcap::fmu::LogCategory::status_warning)) {
      instance->write(dualcap::fmu::LogCategory::status_warning,
                      "fmi2Instantiate: fmuResourceLocation is not a local file URI: " +
                          std::string(fmuResourceLocation));
    }
    return instance.release();  // owned by the importer until fmi2FreeInstance
  } catch (const std::exception& e) {
    try {
      log_without_instance(functions, instanceName, std::string("fmi2Instantiate: ") + e.what());
    } catch (...) {
    }
    return nullptr;
  } catch (...) {
    return nullptr;
  }
}

void fmi2FreeInstance(fmi2Component c) {
  // Always safe to free, whatever the state: the importer gives up the instance.
  const std::unique_ptr<Instance> owned(as_instance(c));
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  return run(c, Call::SetupExperiment, [&](Instance& s) {
    dualcap::fmu::Experiment e;
    e.tolerance_defined = toleranceDefined != fmi2False;
    e.tolerance = tolerance;
    e.start_time = startTime;
    e.stop_time_defined = stopTimeDefined != fmi2False;
    e.stop_time = stopTime;
    return s.setup_experiment(e);
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return run(c, Call::EnterInitializationMode, [](Instance& s) { return s.enter_initialization_mode(); });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return run(c, Call::ExitInitializationMode, [](Instance& s) { return s.exit_initialization_mode(); });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return run(c, Call::Terminate, [](Instance& s) { return s.terminate(); });
}

fmi2Status fmi2Reset(fmi2Component c) {
  return run(c, Call::Reset, [](Instance& s) { return s.reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
  return run(c, Call::GetReal, [&](Instance& s) { return s.get_real(vr, nvr, value); });
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
  return run(c, Call::GetInteger, [&](Instance& s) { return s.get_integer(vr, nvr, value); });
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
  return run(c, Call::GetBoolean, [&](Instance& s) { return s.get_boolean(vr, nvr, value); });
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
  return run(c, Call::GetString, [&](Instance& s) { return s.get_string(vr, nvr, value); });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  return run(c, Call::SetReal, [&](Instance& s) { return s.set_real(vr, nvr, value); });
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
  return run(c, Call::SetInteger, [&](Instance& s) { return s.set_integer(vr, nvr, value); });
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
  return run(c, Call::SetBoolean, [&](Instance& s) { return s.set_boolean(vr, nvr, value); });
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
  return run(c, Call::SetString, [&](Instance& s) { return s.set_string(vr, nvr, value); });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return run(c, Call::GetFMUstate, [&](Instance& s) { return s.get_fmu_state(FMUstate); });
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
  return run(c, Call::SetFMUstate, [&](Instance& s) { return s.set_fmu_state(FMUstate); });
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return run(c, Call::FreeFMUstate, [&](Instance& s) { return s.free_fmu_state(FMUstate); });
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t* size) {
  return run(c, Call::SerializedFMUstateSize,
             [&](Instance& s) { return s.serialized_fmu_state_size(FMUstate, size); });
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size) {
  return run(c, Call::SerializeFMUstate,
             [&](Instance& s) { return s.serialize_fmu_state(FMUstate, serializedState, size); });
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate* FMUstate) {
  return run(c, Call::DeSerializeFMUstate,
             [&](Instance& s) { return s.deserialize_fmu_state(serializedState, size, FMUstate); });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[]) {
  static_cast<void>(vUnknown_ref), static_cast<void>(nUnknown), static_cast<void>(vKnown_ref);
  static_cast<void>(nKnown), static_cast<void>(dvKnown), static_cast<void>(dvUnknown);
  return run(c, Call::GetDirectionalDerivative, [](Instance& s) {
    return s.unsupported(Call::GetDirectionalDerivative,
                         "not provided (providesDirectionalDerivative=\"false\")");
  });
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
  static_cast<void>(vr), static_cast<void>(order), static_cast<void>(value);
  return run(c, Call::SetRealInputDerivatives, [&](Instance& s) {
    if (nvr == 0) return fmi2OK;
    return s.unsupported(Call::SetRealInputDerivatives,
                         "inputs are held constant over a step (canInterpolateInputs=\"false\")");
  });
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
  static_cast<void>(vr), static_cast<void>(order), static_cast<void>(value);
  return run(c, Call::GetRealOutputDerivatives, [&](Instance& s) {
    if (nvr == 0) return fmi2OK;
    return s.unsupported(Call::GetRealOutputDerivatives,
                         "no output derivatives (maxOutputDerivativeOrder=\"0\")");
  });
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
  static_cast<void>(noSetFMUStatePriorToCurrentPoint);  // we keep no history to discard
  return run(c, Call::DoStep, [&](Instance& s) {
    return s.do_step(currentCommunicationPoint, communicationStepSize);
  });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  // Only legal in stepInProgress, which a synchronous step never enters: the guard refuses it.
  return run(c, Call::CancelStep, [](Instance&) { return fmi2OK; });
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
  return run(c, Call::GetStatus, [&](Instance& i) { return i.get_status(s, value); });
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  return run(c, Call::GetRealStatus, [&](Instance& i) { return i.get_real_status(s, value); });
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
  return run(c, Call::GetIntegerStatus, [&](Instance& i) { return i.get_integer_status(s, value); });
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  return run(c, Call::GetBooleanStatus, [&](Instance& i) { return i.get_boolean_status(s, value); });
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
  return run(c, Call::GetStringStatus, [&](Instance& i) { return i.get_string_status(s, value); });
}

}  // extern "C"
