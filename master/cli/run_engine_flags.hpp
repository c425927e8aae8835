// The flags that `dualcap case` and `dualcap sweep` share (engine choice, parameter listing):
// declared once, read once.
#pragma once

#include <cstdio>
#include <span>
#include <stdexcept>
#include <string>

#include "arguments.hpp"
#include "dualcap/master/model/value_text.hpp"
#include "dualcap/sweep/parameter_table.hpp"
#include "dualcap/sweep/run_engine.hpp"

namespace dualcap::cli {

inline constexpr Flag kEngineFlag{"--engine", "KIND", Arity::One,
                                  "fmu (the three FMUs through the master, default) or direct (the libraries in-process)"};
inline constexpr Flag kSystemFlag{"--system", "FILE", Arity::One,
                                  "the capture system for --engine fmu, .ssp or .ssd (default: this build's)"};
inline constexpr Flag kStrictFlag{"--strict", "", Arity::Switch,
                                  "--engine fmu: refuse a system input that no connection drives (default: a warning)"};
inline constexpr Flag kListParametersFlag{"--list-parameters", "", Arity::Switch,
                                          "list the parameter names with unit, default and meaning, and exit"};

struct EngineChoice {
  sweep::EngineFactory factory;
  std::string kind;  // "fmu" or "direct"
  std::string name;  // as reported in summaries: the kind, or "fmu FILE"
};

// --engine, --system and --strict; throws UsageError for an unknown engine, or --system or
// --strict without fmu.
inline EngineChoice engine_choice(const Arguments& args) {
  const std::string engine = args.value("--engine").value_or("fmu");
  const auto kind = sweep::parse_engine_kind(engine);
  if (!kind) throw UsageError("--engine: \"" + engine + "\" is not fmu or direct");
  sweep::EngineOptions options;
  if (const auto system = args.value("--system")) {
    if (*kind != sweep::EngineKind::fmu) throw UsageError("--system goes with --engine fmu");
    options.system_file = *system;
  }
  if (args.has("--strict")) {
    if (*kind != sweep::EngineKind::fmu) throw UsageError("--strict goes with --engine fmu (the system's connections)");
    options.strict = true;
  }
  try {
    return {sweep::engine_factory(*kind, options), engine,
            options.system_file.empty() ? engine : engine + " " + options.system_file};
  } catch (const sweep::MissingSystemError& e) {
    throw std::invalid_argument("--engine fmu: no capture system at " + e.file().string() +
                                " (build the target capture_ssp, or give --system FILE)");
  }
}

// The --set values that sweep::parse_assignments would call "not a number" although they are
// numbers, only beyond a double's range: refused here with what is wrong with them.
inline void refuse_out_of_range_sets(std::span<const std::string> sets) {
  for (const std::string& set : sets) {
    const auto split = master::model::split_assignment(set);
    if (!split) continue;
    if (const auto range = master::model::real_range_problem(split->value)) {
      throw UsageError("--set " + std::string(split->name) + ": \"" + std::string(master::model::trim(split->value)) + "\" " +
                       *range);
    }
  }
}

// `spec` (= `base` with `assignments` applied) checked by the model; a refusal is put on the
// --set that caused it, in the table's name and unit: the model's own check names its internal
// field in SI units (tracking.tracking_angle in rad for control.tracking_angle in deg).
inline void validate_naming_sets(const sweep::RunSpec& base, std::span<const sweep::Assignment> assignments,
                                 const sweep::RunSpec& spec) {
  try {
    spec.validate();
    return;
  } catch (const std::invalid_argument& e) {
    sweep::RunSpec partial = base;
    for (const sweep::Assignment& a : assignments) {
      a.parameter->set(partial, a.value);
      try {
        partial.validate();
      } catch (const std::invalid_argument&) {
        throw UsageError("--set " + a.parameter->name + "=" + master::model::to_text(a.value) +
                         (a.parameter->unit.empty() ? "" : " " + a.parameter->unit) +
                         " is out of the range the model accepts (its check, in the model's own name and SI units: " +
                         e.what() + ")");
      }
    }
    throw;  // not caused by one --set alone
  }
}

// --list-parameters: prints the parameter table and returns true (the command then exits 0).
inline bool list_parameters_if_asked(const Arguments& args) {
  if (!args.has("--list-parameters")) return false;
  std::fputs(sweep::parameter_table().listing(sweep::RunSpec{}).c_str(), stdout);
  return true;
}

}  // namespace dualcap::cli
