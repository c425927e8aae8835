// The FMI 2.0 C ABI as seen by an importer: scalar types, enums, the callback struct and the
// signature of every fmi2 function (FMI 2.0.5, sections 2.1.2-2.1.9 and 4.2). Written here,
// not taken from a vendor header, so the master has no build dependency on any FMU's sources.
#pragma once

#include <cstddef>

namespace dualcap::master::fmi2 {

extern "C" {

using fmi2Component = void*;
using fmi2ComponentEnvironment = void*;
using fmi2FMUstate = void*;
using fmi2ValueReference = unsigned int;
using fmi2Real = double;
using fmi2Integer = int;
using fmi2Boolean = int;  // not bool: the ABI passes an int (fmi2True = 1, fmi2False = 0)
using fmi2Char = char;
using fmi2String = const fmi2Char*;
using fmi2Byte = char;

inline constexpr fmi2Boolean fmi2True = 1;
inline constexpr fmi2Boolean fmi2False = 0;

enum fmi2Status : int {
  fmi2OK = 0,
  fmi2Warning = 1,
  fmi2Discard = 2,
  fmi2Error = 3,
  fmi2Fatal = 4,
  fmi2Pending = 5,
};

enum fmi2Type : int { fmi2ModelExchange = 0, fmi2CoSimulation = 1 };

enum fmi2StatusKind : int {
  fmi2DoStepStatus = 0,
  fmi2PendingStatus = 1,
  fmi2LastSuccessfulTime = 2,
  fmi2Terminated = 3,
};

// Variadic: the FMU passes a printf format and its arguments.
using fmi2CallbackLogger = void (*)(fmi2ComponentEnvironment, fmi2String instance_name, fmi2Status,
                                    fmi2String category, fmi2String message, ...);
using fmi2CallbackAllocateMemory = void* (*)(std::size_t count, std::size_t size);
using fmi2CallbackFreeMemory = void (*)(void*);
using fmi2StepFinished = void (*)(fmi2ComponentEnvironment, fmi2Status);

// Field order is part of the ABI.
struct fmi2CallbackFunctions {
  fmi2CallbackLogger logger;
  fmi2CallbackAllocateMemory allocateMemory;
  fmi2CallbackFreeMemory freeMemory;
  fmi2StepFinished stepFinished;
  fmi2ComponentEnvironment componentEnvironment;
};

// ---- Common functions (FMI 2.0.5 section 2.1)
using fmi2GetTypesPlatformTYPE = const char*();
using fmi2GetVersionTYPE = const char*();
using fmi2SetDebugLoggingTYPE = fmi2Status(fmi2Component, fmi2Boolean, std::size_t,
                                           const fmi2String[]);
using fmi2InstantiateTYPE = fmi2Component(fmi2String, fmi2Type, fmi2String, fmi2String,
                                          const fmi2CallbackFunctions*, fmi2Boolean, fmi2Boolean);
using fmi2FreeInstanceTYPE = void(fmi2Component);
using fmi2SetupExperimentTYPE = fmi2Status(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real,
                                           fmi2Boolean, fmi2Real);
using fmi2EnterInitializationModeTYPE = fmi2Status(fmi2Component);
using fmi2ExitInitializationModeTYPE = fmi2Status(fmi2Component);
using fmi2TerminateTYPE = fmi2Status(fmi2Component);
using fmi2ResetTYPE = fmi2Status(fmi2Component);
using fmi2GetRealTYPE = fmi2Status(fmi2Component, const fmi2ValueReference[], std::size_t,
                                   fmi2Real[]);
using fmi2GetIntegerTYPE = fmi2Status(fmi2Component, const fmi2ValueReference[], std::size_t,
                                      fmi2Integer[]);
using fmi2GetBooleanTYPE = fmi2Status(fmi2Component, const fmi2ValueReference[], std::size_t,
                                      fmi2Boolean[]);
using fmi2GetStringTYPE = fmi2Status(fmi2Component, const fmi2ValueReference[], std::size_t,
                                     fmi2String[]);
using fmi2SetRealTYPE = fmi2Status(fmi2Component, const fmi2ValueReference[], std::size_t,
                                   const fmi2Real[]);
using fmi2SetIntegerTYPE = fmi2Status(fmi2Component, const fmi2ValueReference[], std::size_t,
                                      const fmi2Integer[]);
using fmi2SetBooleanTYPE = fmi2Status(fmi2Component, const fmi2ValueReference[], std::size_t,
                                      const fmi2Boolean[]);
using fmi2SetStringTYPE = fmi2Status(fmi2Component, const fmi2ValueReference[], std::size_t,
                                     const fmi2String[]);
using fmi2GetFMUstateTYPE = fmi2Status(fmi2Component, fmi2FMUstate*);
using fmi2SetFMUstateTYPE = fmi2Status(fmi2Component, fmi2FMUstate);
using fmi2FreeFMUstateTYPE = fmi2Status(fmi2Component, fmi2FMUstate*);
using fmi2SerializedFMUstateSizeTYPE = fmi2Status(fmi2Component, fmi2FMUstate, std::size_t*);
using fmi2SerializeFMUstateTYPE = fmi2Status(fmi2Component, fmi2FMUstate, fmi2Byte[], std::size_t);
using fmi2DeSerializeFMUstateTYPE = fmi2Status(fmi2Component, const fmi2Byte[], std::size_t,
                                               fmi2FMUstate*);
using fmi2GetDirectionalDerivativeTYPE = fmi2Status(fmi2Component, const fmi2ValueReference[],
                                                    std::size_t, const fmi2ValueReference[],
                                                    std::size_t, const fmi2Real[], fmi2Real[]);

// ---- Co-simulation functions (FMI 2.0.5 section 4.2)
using fmi2SetRealInputDerivativesTYPE = fmi2Status(fmi2Component, const fmi2ValueReference[],
                                                   std::size_t, const fmi2Integer[],
                                                   const fmi2Real[]);
using fmi2GetRealOutputDerivativesTYPE = fmi2Status(fmi2Component, const fmi2ValueReference[],
                                                    std::size_t, const fmi2Integer[], fmi2Real[]);
using fmi2DoStepTYPE = fmi2Status(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
using fmi2CancelStepTYPE = fmi2Status(fmi2Component);
using fmi2GetStatusTYPE = fmi2Status(fmi2Component, const fmi2StatusKind, fmi2Status*);
using fmi2GetRealStatusTYPE = fmi2Status(fmi2Component, const fmi2StatusKind, fmi2Real*);
using fmi2GetIntegerStatusTYPE = fmi2Status(fmi2Component, const fmi2StatusKind, fmi2Integer*);
using fmi2GetBooleanStatusTYPE = fmi2Status(fmi2Component, const fmi2StatusKind, fmi2Boolean*);
using fmi2GetStringStatusTYPE = fmi2Status(fmi2Component, const fmi2StatusKind, fmi2String*);

}  // extern "C"

}  // namespace dualcap::master::fmi2
