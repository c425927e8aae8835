// The names under which a case or a sweep sets a parameter (--set NAME=VALUE, grid files,
// Monte Carlo distributions), declared once in one table: name, unit, kind, description and
// how to read and write it on a RunSpec. Everything else (parsing, the listing, the errors,
// the sweep columns) is derived from the table.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dualcap/sweep/run_spec.hpp"

namespace dualcap::sweep {

enum class ValueKind {
  real,
  integer,  // a whole number (an enumeration or a count)
  boolean,  // 0 or 1 (also written false / true)
};

struct Parameter {
  std::string name;         // "contact.stiffness"
  std::string unit;         // "N/m"; "deg" where the table converts to the units' radians
  ValueKind kind = ValueKind::real;
  std::string description;
  std::function<double(const RunSpec&)> get;
  std::function<void(RunSpec&, double)> set;  // value in `unit`; keeps shared geometry consistent
};

class ParameterTable {
 public:
  explicit ParameterTable(std::vector<Parameter> parameters);

  [[nodiscard]] std::span<const Parameter> parameters() const noexcept { return parameters_; }
  [[nodiscard]] const Parameter* find(std::string_view name) const noexcept;
  // Throws std::invalid_argument "unknown parameter "NAME" (known: a, b, ...)".
  [[nodiscard]] const Parameter& at(std::string_view name) const;
  // One line per parameter: name, unit, kind, the value in `defaults`, description.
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
