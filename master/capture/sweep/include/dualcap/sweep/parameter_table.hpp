// The names under which a case or a sweep sets a parameter (--set NAME=VALUE, grid files,
// Monte Carlo distributions): name, unit, kind, description and how to read and write it on a
// RunSpec. Everything else (parsing, the listing, the errors, the sweep columns) is derived from
// the table, and the table from the units' own declarations (src/capture_parameters.cpp):
//  - one row per unit parameter (direct::unit_parameters(), component.variable as
//    `dualcap info build/capture.ssp` shows them, in the FMU's unit); a variable that a later
//    unit declares under the same name (the robot in plant and controller, the radii and the base
//    size in contact) is a mirror of the first: a name of the same row, always set with it;
//  - run-level names (run.*): the communication steps, the end time and the outcome thresholds;
//  - aliases: convenience names that set several rows at once (V_h, both arms' links), listed
//    with what they expand to.
#pragma once

#include <functional>
#include <span>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/direct/unit_parameters.hpp"
#include "dualcap/sweep/run_spec.hpp"

namespace dualcap::sweep {

// A value's kind as the units declare it: real, integer (a whole number, an enumeration or a
// count), boolean (0 or 1, also written false / true). Run-level rows are real.
using ValueKind = direct::ParameterKind;

enum class Scope {
  system,  // a variable of the capture system (name = component.variable), and its mirrors
  run,     // of the run, not of a unit (run.step, run.end_time, run.reach_limit, ...)
  alias,   // sets several system variables (`writes`) at once
};

struct Parameter {
  std::string name;         // "contact.contact.stiffness"
  std::string unit;         // "N/m", the FMU variable's unit ("deg" where the library keeps radians)
  ValueKind kind = ValueKind::real;
  std::string description;
  std::function<double(const RunSpec&)> get;
  std::function<void(RunSpec&, double)> set;  // value in `unit`; keeps shared geometry consistent
  Scope scope = Scope::system;
  // The system variables this value goes to on the FMU path: the name and its mirrors (system);
  // the expansion (alias, informational: its system rows carry the values); none (run).
  std::vector<std::string> writes;
};

// A variable that `a` and `b` both set (one parameter twice, an alias and a name of its
// expansion, a name and its mirror), or nothing: one grid, distribution file or set of --set
// values may set each variable once.
[[nodiscard]] std::optional<std::string> common_variable(const Parameter& a, const Parameter& b);

class ParameterTable {
 public:
  explicit ParameterTable(std::vector<Parameter> parameters);

  [[nodiscard]] std::span<const Parameter> parameters() const noexcept { return parameters_; }
  // By name, or by the name of a mirror (controller.arm1.link3.length is plant.arm1.link3.length).
  [[nodiscard]] const Parameter* find(std::string_view name) const noexcept;
  // Throws std::invalid_argument "unknown parameter "NAME" (known: a, b, ...)", or for a name
  // that ends just one row's name after its component (or its group), "did you mean ...?".
  [[nodiscard]] const Parameter& at(std::string_view name) const;
  // One line per parameter: name, unit, kind, the value in `defaults`, description; mirrors and
  // alias expansions on a line of their own below.
  [[nodiscard]] std::string listing(const RunSpec& defaults) const;

 private:
  std::vector<Parameter> parameters_;
};

// The table of the capture scenario (immutable, built once).
[[nodiscard]] const ParameterTable& parameter_table();

// VALUE as a number of the parameter's kind: std::invalid_argument naming the parameter and the
// text ("contact.stiffness: "abc" is not a number", "integrator.method: 0.5 is not a whole number").
[[nodiscard]] double parse_value(const Parameter& parameter, std::string_view text);
// A number already parsed (grid and Monte Carlo values) checked against the parameter's kind.
void check_kind(const Parameter& parameter, double value);

struct Assignment {
  const Parameter* parameter = nullptr;
  double value = 0.0;
};

// "NAME=VALUE" against the table (std::invalid_argument for a missing '=', an unknown name or a
// bad value).
[[nodiscard]] Assignment parse_assignment(std::string_view text);
[[nodiscard]] std::vector<Assignment> parse_assignments(std::span<const std::string> texts);
void apply(RunSpec& spec, std::span<const Assignment> assignments);

}  // namespace dualcap::sweep
