#include "call_sequence_model.hpp"

namespace dualcap::robustness {

std::string_view name(Fn f) {
  switch (f) {
    case Fn::SetDebugLogging: return "fmi2SetDebugLogging";
    case Fn::SetupExperiment: return "fmi2SetupExperiment";
    case Fn::EnterInitializationMode: return "fmi2EnterInitializationMode";
    case Fn::ExitInitializationMode: return "fmi2ExitInitializationMode";
    case Fn::Terminate: return "fmi2Terminate";
    case Fn::Reset: return "fmi2Reset";
    case Fn::GetReal: return "fmi2GetReal";
    case Fn::GetInteger: return "fmi2GetInteger";
    case Fn::GetBoolean: return "fmi2GetBoolean";
    case Fn::GetString: return "fmi2GetString";
    case Fn::SetReal: return "fmi2SetReal";
    case Fn::SetInteger: return "fmi2SetInteger";
    case Fn::SetBoolean: return "fmi2SetBoolean";
    case Fn::SetString: return "fmi2SetString";
    case Fn::GetFMUstate: return "fmi2GetFMUstate";
    case Fn::SetFMUstate: return "fmi2SetFMUstate";
    case Fn::FreeFMUstate: return "fmi2FreeFMUstate";
    case Fn::SerializedFMUstateSize: return "fmi2SerializedFMUstateSize";
    case Fn::SerializeFMUstate: return "fmi2SerializeFMUstate";
    case Fn::DeSerializeFMUstate: return "fmi2DeSerializeFMUstate";
    case Fn::GetDirectionalDerivative: return "fmi2GetDirectionalDerivative";
    case Fn::SetRealInputDerivatives: return "fmi2SetRealInputDerivatives";
    case Fn::GetRealOutputDerivatives: return "fmi2GetRealOutputDerivatives";
    case Fn::DoStep: return "fmi2DoStep";
    case Fn::CancelStep: return "fmi2CancelStep";
    case Fn::GetStatus: return "fmi2GetStatus";
    case Fn::GetRealStatus: return "fmi2GetRealStatus";
    case Fn::GetIntegerStatus: return "fmi2GetIntegerStatus";
    case Fn::GetBooleanStatus: return "fmi2GetBooleanStatus";
    case Fn::GetStringStatus: return "fmi2GetStringStatus";
    case Fn::count: break;
  }
  return "?";
}

}  // namespace dualcap::robustness
