// Every fmi2 entry point of one FMU binary, resolved once when the binary is loaded, so that a
// call on the hot path is one indirect call and never a symbol look-up.
#pragma once

#include "dualcap/master/fmi/fmi2_abi.hpp"

namespace dualcap::master {

class SharedLibrary;

struct Fmi2Functions {
  // Common API (FMI 2.0.5 section 2.1)
  fmi2::fmi2GetTypesPlatformTYPE* getTypesPlatform = nullptr;
  fmi2::fmi2GetVersionTYPE* getVersion = nullptr;
  fmi2::fmi2SetDebugLoggingTYPE* setDebugLogging = nullptr;
  fmi2::fmi2InstantiateTYPE* instantiate = nullptr;
  fmi2::fmi2FreeInstanceTYPE* freeInstance = nullptr;
  fmi2::fmi2SetupExperimentTYPE* setupExperiment = nullptr;
  fmi2::fmi2EnterInitializationModeTYPE* enterInitializationMode = nullptr;
  fmi2::fmi2ExitInitializationModeTYPE* exitInitializationMode = nullptr;
  fmi2::fmi2TerminateTYPE* terminate = nullptr;
  fmi2::fmi2ResetTYPE* reset = nullptr;
  fmi2::fmi2GetRealTYPE* getReal = nullptr;
  fmi2::fmi2GetIntegerTYPE* getInteger = nullptr;
  fmi2::fmi2GetBooleanTYPE* getBoolean = nullptr;
  fmi2::fmi2GetStringTYPE* getString = nullptr;
  fmi2::fmi2SetRealTYPE* setReal = nullptr;
  fmi2::fmi2SetIntegerTYPE* setInteger = nullptr;
  fmi2::fmi2SetBooleanTYPE* setBoolean = nullptr;
  fmi2::fmi2SetStringTYPE* setString = nullptr;
  fmi2::fmi2GetFMUstateTYPE* getFMUstate = nullptr;
  fmi2::fmi2SetFMUstateTYPE* setFMUstate = nullptr;
  fmi2::fmi2FreeFMUstateTYPE* freeFMUstate = nullptr;
  fmi2::fmi2SerializedFMUstateSizeTYPE* serializedFMUstateSize = nullptr;
  fmi2::fmi2SerializeFMUstateTYPE* serializeFMUstate = nullptr;
  fmi2::fmi2DeSerializeFMUstateTYPE* deSerializeFMUstate = nullptr;
  fmi2::fmi2GetDirectionalDerivativeTYPE* getDirectionalDerivative = nullptr;
  // Co-simulation API (FMI 2.0.5 section 4.2)
  fmi2::fmi2SetRealInputDerivativesTYPE* setRealInputDerivatives = nullptr;
  fmi2::fmi2GetRealOutputDerivativesTYPE* getRealOutputDerivatives = nullptr;
  fmi2::fmi2DoStepTYPE* doStep = nullptr;
  fmi2::fmi2CancelStepTYPE* cancelStep = nullptr;
  fmi2::fmi2GetStatusTYPE* getStatus = nullptr;
  fmi2::fmi2GetRealStatusTYPE* getRealStatus = nullptr;
  fmi2::fmi2GetIntegerStatusTYPE* getIntegerStatus = nullptr;
  fmi2::fmi2GetBooleanStatusTYPE* getBooleanStatus = nullptr;
  fmi2::fmi2GetStringStatusTYPE* getStringStatus = nullptr;

  // Resolves every function the standard requires of a co-simulation FMU. Throws LoadError
  // naming all the missing symbols at once, so one run tells the FMU's author everything.
  static Fmi2Functions resolve(const SharedLibrary& library);
};

}  // namespace dualcap::master
