// One FMI 2.0 scalar variable as a model declares it: everything modelDescription.xml says
// about it, plus where its value lives. Declared once; the XML, the GUID, the value-reference
// dispatch and the FMU state are all derived from these declarations.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/fmi2/fmi2_types.h"

namespace dualcap::fmu {

using ValueReference = fmi2ValueReference;

enum class Type : std::uint8_t { real, integer, boolean, string };
enum class Causality : std::uint8_t { parameter, calculated_parameter, input, output, local };
enum class Variability : std::uint8_t { constant, fixed, tunable, discrete, continuous };
enum class Initial : std::uint8_t { none, exact, approx, calculated };  // none: attribute omitted

// Checked by the layer at fmi2ExitInitializationMode, before the model sees the value, so the
// log line names the FMI variable. Real values must be finite under every check but `none`.
enum class Check : std::uint8_t { none, finite, non_negative, positive };

std::string_view to_string(Type t);
std::string_view to_string(Causality c);
std::string_view to_string(Variability v);
std::string_view to_string(Initial i);  // "" for none

struct Variable {
  std::string name;  // structured: "arm1.q[2]"
  ValueReference vr = 0;  // == index in the model's table (ScalarVariable index - 1)
  Type type = Type::real;
  Causality causality = Causality::local;
  Variability variability = Variability::continuous;
  Initial initial = Initial::none;
  std::string unit;         // must be in the unit catalogue (units.hpp); "" for none
  std::string description;

  bool has_start = false;
  double start_real = 0.0;
  int start_integer = 0;
  bool start_boolean = false;
  std::string start_string;

  std::optional<double> min;  // Real and Integer only; written to the XML and checked
  std::optional<double> max;
  Check check = Check::none;

  // Outputs: value references of the inputs this output depends on at communication points
  // (ModelStructure/Outputs). Empty: depends only on the unit's states.
  std::vector<ValueReference> dependencies;

  // Name of the field in the physics library's parameter struct ("arms[1].links[2].mass"),
  // so that a library validation message can be reported with the FMI name.
  std::string library_field;

  // Where the value lives, inside the model object; exactly one is set, matching `type`.
  double* real = nullptr;
  int* integer = nullptr;
  bool* boolean = nullptr;
  std::string* string = nullptr;

  bool is_parameter() const { return causality == Causality::parameter; }
  bool is_input() const { return causality == Causality::input; }
  bool is_output() const { return causality == Causality::output; }
  // Part of InitialUnknowns (FMI 2.0 §2.2.8; Co-Simulation exposes no derivatives).
  bool is_initial_unknown() const {
    return (causality == Causality::output &&
            (initial == Initial::approx || initial == Initial::calculated)) ||
           causality == Causality::calculated_parameter;
  }
};

}  // namespace dualcap::fmu
