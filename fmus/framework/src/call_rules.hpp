// The Co-Simulation calling sequence of FMI 2.0.5 (§4.2.4, the state table), written as data:
// for every entry point, the set of states in which it may be called. One check in the layer
// consults it, so every misuse gets the same answer: a log line and fmi2Error.
//
// fmi2FreeInstance has no row: it returns no status to refuse with, and freeing is safe in
// every state (fmi2_functions.cpp deletes the instance without consulting the layer).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace dualcap::fmu {

using ModeMask = std::uint16_t;

enum class Mode : ModeMask {
  instantiated = 1U << 0,
  initialization_mode = 1U << 1,
  step_complete = 1U << 2,
  step_in_progress = 1U << 3,  // never entered: our steps are synchronous
  step_failed = 1U << 4,
  step_canceled = 1U << 5,
  terminated = 1U << 6,
  error = 1U << 7,
  fatal = 1U << 8,
};

constexpr ModeMask bit(Mode m) { return static_cast<ModeMask>(m); }
constexpr ModeMask operator|(Mode a, Mode b) { return static_cast<ModeMask>(bit(a) | bit(b)); }
constexpr ModeMask operator|(ModeMask a, Mode b) { return static_cast<ModeMask>(a | bit(b)); }

std::string_view to_string(Mode m);

enum class Call : std::uint8_t {
  SetDebugLogging,
  SetupExperiment,
  EnterInitializationMode,
  ExitInitializationMode,
  Terminate,
  Reset,
  GetReal,
  GetInteger,
  GetBoolean,
  GetString,
  SetReal,
  SetInteger,
  SetBoolean,
  SetString,
  GetFMUstate,
  SetFMUstate,
  FreeFMUstate,
  SerializedFMUstateSize,
  SerializeFMUstate,
  DeSerializeFMUstate,
  GetDirectionalDerivative,
  SetRealInputDerivatives,
  GetRealOutputDerivatives,
  DoStep,
  CancelStep,
  GetStatus,
  GetRealStatus,
  GetIntegerStatus,
  GetBooleanStatus,
  GetStringStatus,
  count
};

struct CallRule {
  Call call;
  std::string_view function;
  ModeMask allowed;
};

namespace mask {
using enum Mode;
inline constexpr ModeMask kAnyLive = instantiated | initialization_mode | step_complete |
                                     step_in_progress | step_failed | step_canceled | terminated |
                                     error;
// Reset and the FMU-state calls: every live state but a step in progress.
inline constexpr ModeMask kResetOrState = instantiated | initialization_mode | step_complete |
                                          step_failed | step_canceled | terminated | error;
inline constexpr ModeMask kGetValue = initialization_mode | step_complete | step_failed |
                                      step_canceled | terminated | error;
inline constexpr ModeMask kSetValue = instantiated | initialization_mode | step_complete;
inline constexpr ModeMask kStatus = step_complete | step_in_progress | step_failed | terminated;
}  // namespace mask

inline constexpr std::array<CallRule, static_cast<std::size_t>(Call::count)> kCallRules{{
    {Call::SetDebugLogging, "fmi2SetDebugLogging", mask::kAnyLive},
    {Call::SetupExperiment, "fmi2SetupExperiment", bit(Mode::instantiated)},
    {Call::EnterInitializationMode, "fmi2EnterInitializationMode", bit(Mode::instantiated)},
    {Call::ExitInitializationMode, "fmi2ExitInitializationMode", bit(Mode::initialization_mode)},
    {Call::Terminate, "fmi2Terminate", Mode::step_complete | Mode::step_failed},
    {Call::Reset, "fmi2Reset", mask::kResetOrState},
    {Call::GetReal, "fmi2GetReal", mask::kGetValue},
    {Call::GetInteger, "fmi2GetInteger", mask::kGetValue},
    {Call::GetBoolean, "fmi2GetBoolean", mask::kGetValue},
    {Call::GetString, "fmi2GetString", mask::kGetValue},
    {Call::SetReal, "fmi2SetReal", mask::kSetValue},
    {Call::SetInteger, "fmi2SetInteger", mask::kSetValue},
    {Call::SetBoolean, "fmi2SetBoolean", mask::kSetValue},
    {Call::SetString, "fmi2SetString", mask::kSetValue},
    {Call::GetFMUstate, "fmi2GetFMUstate", mask::kResetOrState},
    {Call::SetFMUstate, "fmi2SetFMUstate", mask::kResetOrState},
    {Call::FreeFMUstate, "fmi2FreeFMUstate", mask::kResetOrState},
    {Call::SerializedFMUstateSize, "fmi2SerializedFMUstateSize", mask::kResetOrState},
    {Call::SerializeFMUstate, "fmi2SerializeFMUstate", mask::kResetOrState},
    {Call::DeSerializeFMUstate, "fmi2DeSerializeFMUstate", mask::kResetOrState},
    {Call::GetDirectionalDerivative, "fmi2GetDirectionalDerivative", mask::kGetValue},
    {Call::SetRealInputDerivatives, "fmi2SetRealInputDerivatives", mask::kSetValue},
    {Call::GetRealOutputDerivatives, "fmi2GetRealOutputDerivatives",
     Mode::step_complete | Mode::step_failed | Mode::step_canceled | Mode::terminated |
         Mode::error},
    {Call::DoStep, "fmi2DoStep", bit(Mode::step_complete)},
    {Call::CancelStep, "fmi2CancelStep", bit(Mode::step_in_progress)},
    {Call::GetStatus, "fmi2GetStatus", mask::kStatus},
    {Call::GetRealStatus, "fmi2GetRealStatus", mask::kStatus},
    {Call::GetIntegerStatus, "fmi2GetIntegerStatus", mask::kStatus},
    {Call::GetBooleanStatus, "fmi2GetBooleanStatus", mask::kStatus},
    {Call::GetStringStatus, "fmi2GetStringStatus", mask::kStatus},
}};

constexpr const CallRule& rule(Call c) { return kCallRules[static_cast<std::size_t>(c)]; }

// The table is indexed by Call: a row out of place would silently apply another rule.
constexpr bool rules_in_order() {
  for (std::size_t i = 0; i < kCallRules.size(); ++i) {
    if (static_cast<std::size_t>(kCallRules[i].call) != i) return false;
  }
  return true;
}
static_assert(rules_in_order());

}  // namespace dualcap::fmu
