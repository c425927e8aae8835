// The flags that `dualcap case` and `dualcap sweep` share (engine choice, parameter listing):
// declared once, read once.
#pragma once

#include <cstdio>
#include <string>

#include "arguments.hpp"
#include "dualcap/sweep/parameter_table.hpp"
#include "dualcap/sweep/run_engine.hpp"

namespace dualcap::cli {

inline constexpr Flag kEngineFlag{"--engine", "KIND", Arity::One,
                                  "fmu (the three FMUs through the master, default) or direct (the libraries in-process)"};
inline constexpr Flag kSystemFlag{"--system", "FILE", Arity::One,
                                  "the capture system for --engine fmu, .ssp or .ssd (default: this build's)"};
inline constexpr Flag kListParametersFlag{"--list-parameters", "", Arity::Switch,
                                          "list the parameter names with unit, default and meaning, and exit"};

struct EngineChoice {
  sweep::EngineFactory factory;
  std::string kind;  // "fmu" or "direct"
  std::string name;  // as reported in summaries: the kind, or "fmu FILE"
};

// --engine and --system; throws UsageError for an unknown engine or --system without fmu.
inline EngineChoice engine_choice(const Arguments& args) {
  const std::string engine = args.value("--engine").value_or("fmu");
  const auto kind = sweep::parse_engine_kind(engine);
  if (!kind) throw UsageError("--engine: \"" + engine + "\" is not fmu or direct");
  sweep::EngineOptions options;
  if (const auto system = args.value("--system")) {
    if (*kind != sweep::EngineKind::fmu) throw UsageError("--system goes with --engine fmu");
    options.system_file = *system;
  }
  return {sweep::engine_factory(*kind, options), engine,
          options.system_file.empty() ? engine : engine + " " + options.system_file};
}

// --list-parameters: prints the parameter table and returns true (the command then exits 0).
inline bool list_parameters_if_asked(const Arguments& args) {
  if (!args.has("--list-parameters")) return false;
  std::fputs(sweep::parameter_table().listing(sweep::RunSpec{}).c_str(), stdout);
  return true;
}

}  // namespace dualcap::cli
