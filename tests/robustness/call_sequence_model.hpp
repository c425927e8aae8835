// The FMI 2.0.5 Co-Simulation calling sequence (§4.2.4, Fig. 8 and the state table), written
// here again, from the standard and independently of fmus/framework/src/call_rules.hpp, as the
// reference the random-call property test compares our FMUs against.
#pragma once

#include <cstdint>
#include <string_view>

namespace dualcap::robustness {

// The states an importer can observe; stepInProgress is never entered (synchronous steps).
enum class State : std::uint16_t {
  instantiated = 1U << 0,
  initialization_mode = 1U << 1,
  step_complete = 1U << 2,
  step_failed = 1U << 3,
  step_canceled = 1U << 4,
  terminated = 1U << 5,
  error = 1U << 6,
  fatal = 1U << 7,
};

constexpr std::uint16_t operator|(State a, State b) {
  return static_cast<std::uint16_t>(static_cast<std::uint16_t>(a) | static_cast<std::uint16_t>(b));
}
constexpr std::uint16_t operator|(std::uint16_t a, State b) {
  return static_cast<std::uint16_t>(a | static_cast<std::uint16_t>(b));
}

// The entry points the test calls on a live instance (fmi2Instantiate and fmi2FreeInstance
// are exercised separately: the first has no instance, the second ends it).
enum class Fn : std::uint8_t {
  SetDebugLogging, SetupExperiment, EnterInitializationMode, ExitInitializationMode, Terminate,
  Reset, GetReal, GetInteger, GetBoolean, GetString, SetReal, SetInteger, SetBoolean, SetString,
  GetFMUstate, SetFMUstate, FreeFMUstate, SerializedFMUstateSize, SerializeFMUstate,
  DeSerializeFMUstate, GetDirectionalDerivative, SetRealInputDerivatives,
  GetRealOutputDerivatives, DoStep, CancelStep, GetStatus, GetRealStatus, GetIntegerStatus,
  GetBooleanStatus, GetStringStatus, count
};

std::string_view name(Fn f);

// States in which the standard allows `f` (a column of the table, read per row).
constexpr std::uint16_t allowed_states(Fn f) {
  using enum State;
  // "error" allows what lets an importer look at and recover an instance: get, reset, free,
  // FMU state; "terminated" allows get, reset, free and FMU state.
  constexpr std::uint16_t everywhere = instantiated | initialization_mode | step_complete |
                                       step_failed | step_canceled | terminated | error;
  constexpr std::uint16_t can_get = initialization_mode | step_complete | step_failed |
                                    step_canceled | terminated | error;
  constexpr std::uint16_t can_set = instantiated | initialization_mode | step_complete;
  switch (f) {
    case Fn::SetDebugLogging:
    case Fn::Reset:
    case Fn::GetFMUstate:
    case Fn::SetFMUstate:
    case Fn::FreeFMUstate:
    case Fn::SerializedFMUstateSize:
    case Fn::SerializeFMUstate:
    case Fn::DeSerializeFMUstate: return everywhere;
    case Fn::SetupExperiment:
    case Fn::EnterInitializationMode: return static_cast<std::uint16_t>(instantiated);
    case Fn::ExitInitializationMode: return static_cast<std::uint16_t>(initialization_mode);
    case Fn::Terminate: return step_complete | step_failed;
    case Fn::GetReal:
    case Fn::GetInteger:
    case Fn::GetBoolean:
    case Fn::GetString:
    case Fn::GetDirectionalDerivative: return can_get;
    case Fn::SetReal:
    case Fn::SetInteger:
    case Fn::SetBoolean:
    case Fn::SetString:
    case Fn::SetRealInputDerivatives: return can_set;
    case Fn::GetRealOutputDerivatives: return step_complete | step_failed | step_canceled | terminated | error;
    case Fn::DoStep: return static_cast<std::uint16_t>(step_complete);
    case Fn::CancelStep: return 0;  // stepInProgress only
    case Fn::GetStatus:
    case Fn::GetRealStatus:
    case Fn::GetIntegerStatus:
    case Fn::GetBooleanStatus:
    case Fn::GetStringStatus: return step_complete | step_failed | terminated;
    case Fn::count: break;
  }
  return 0;
}

constexpr bool allowed(Fn f, State s) { return (allowed_states(f) & static_cast<std::uint16_t>(s)) != 0; }

}  // namespace dualcap::robustness
